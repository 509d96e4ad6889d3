// mrt-bench: renders its own frames, times libmrt stage by stage and end to
// end, times the equivalent OpenCV CPU pipeline on the same frames, and
// reports both with their accuracy.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "bench_frames.hpp"
#include "bench_options.hpp"
#include "tool_exit.hpp"
#include "bench_report.hpp"
#include "bench_results.hpp"
#include "mrt/mrt.h"
#include "mrt_runner.hpp"
#include "opencv_baseline.hpp"

using namespace mrt::bench;

namespace {

// Alternating blocks of the one-frame-at-a-time and the submit/collect runs
// (each options.reps frames): three, so that a burst of other load lands
// on both modes rather than on one.
constexpr int kPipelinedBlocks = 3;
// Pairs of blocks, uncalibrated and calibrated (--calibrated): the 5 %
// the two may differ by (issue 12) is the size of this machine's drift
// over a few blocks, so the ratio takes many pairs and their median.
constexpr int kCalibratedPairs = 12;
// Pairs of blocks, cores asleep and kept awake (--paced): the two differ by
// 1.5-2 x, so fewer pairs tell them apart.
constexpr int kPacedPairs = 4;

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

double load_average() {
  std::ifstream f("/proc/loadavg");
  double v = -1;
  if (!(f >> v)) return -1;
  return v;
}

// The worker count PoCL's pthread device uses: its cap if set, else all cores.
int cpu_threads() {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::string cap = env_or_empty("POCL_MAX_PTHREAD_COUNT");
  if (!cap.empty()) {
    char* end = nullptr;
    const long v = std::strtol(cap.c_str(), &end, 10);
    if (*end == '\0' && v > 0 && v < static_cast<long>(cores)) return static_cast<int>(v);
  }
  return static_cast<int>(cores);
}

int run(const BenchOptions& o) {
  mrt_context* raw = nullptr;
  const mrt_status s = mrt_context_create(o.device.empty() ? nullptr : o.device.c_str(), &raw);
  if (s != MRT_SUCCESS) {
    std::fprintf(stderr, "mrt-bench: no OpenCL context for device '%s': %s\n%s\n", o.device.c_str(),
                 mrt_status_string(s), mrt_last_error());
    return 1;
  }
  std::unique_ptr<mrt_context, void (*)(mrt_context*)> ctx(raw, mrt_context_destroy);

  const int threads = cpu_threads();
  cv::setNumThreads(threads);

  BenchRun bench;
  bench.options = o;
  MachineInfo& m = bench.machine;
  m.device = mrt_context_device_name(ctx.get());
  m.library_version = mrt_version_string();
  m.cores = std::thread::hardware_concurrency();
  m.opencv_threads = cv::getNumThreads();
  m.opencv_version = CV_VERSION;
  m.pocl_max_pthread_count = env_or_empty("POCL_MAX_PTHREAD_COUNT");
  m.mrt_device_env = env_or_empty("MRT_DEVICE");
  m.load_before = load_average();
  std::fprintf(stderr, "mrt-bench: device %s, %d CPU threads\n", m.device.c_str(), threads);

  // Everything is rendered and warmed up before any timing starts.
  std::vector<std::unique_ptr<FrameSet>> sets;
  std::vector<std::unique_ptr<MrtSetRunner>> mrt_runs;
  std::vector<std::unique_ptr<OpenCvSetRunner>> cv_runs;
  for (const SetSpec& spec : o.sets) {
    std::fprintf(stderr, "mrt-bench: %s: rendering %d frames, warming up\n", spec.name().c_str(), o.frames);
    sets.push_back(std::make_unique<FrameSet>(render_frame_set(spec, o.frames, o.seed)));
    mrt_runs.push_back(std::make_unique<MrtSetRunner>(ctx.get(), *sets.back(), o));
    if (o.opencv) cv_runs.push_back(std::make_unique<OpenCvSetRunner>(*sets.back(), o, threads));
  }
  // Round-robin over sets and pipelines: a burst of other load on the
  // machine then hits every set alike, so ratios and speed-ups stay fair.
  std::fprintf(stderr, "mrt-bench: latency, %d reps per set%s, interleaved\n", o.reps,
               o.opencv ? " and pipeline" : "");
  for (int i = 0; i < o.reps; ++i)
    for (size_t k = 0; k < sets.size(); ++k) {
      mrt_runs[k]->latency_rep(i);
      if (o.opencv) cv_runs[k]->rep(i);
    }
  for (size_t k = 0; k < sets.size(); ++k) {
    std::fprintf(stderr, "mrt-bench: %s: throughput, K = 1..%d in flight\n", sets[k]->spec.name().c_str(),
                 o.inflight);
    mrt_runs[k]->measure_throughput();
    std::fprintf(stderr, "mrt-bench: %s: one tracker, one frame at a time vs submit/collect, %d blocks each\n",
                 sets[k]->spec.name().c_str(), kPipelinedBlocks);
    mrt_runs[k]->measure_pipelined(kPipelinedBlocks);
    if (o.paced_ms > 0) {
      std::fprintf(stderr, "mrt-bench: %s: one frame every %d ms, cores asleep vs kept awake, %d pairs of blocks\n",
                   sets[k]->spec.name().c_str(), o.paced_ms, kPacedPairs);
      mrt_runs[k]->measure_paced(kPacedPairs, o.paced_ms);
    }
    if (o.calibrated) {
      std::fprintf(stderr, "mrt-bench: %s: uncalibrated vs a calibrated 2 x 2 rig, %d pairs of blocks\n",
                   sets[k]->spec.name().c_str(), kCalibratedPairs);
      mrt_runs[k]->measure_calibrated(kCalibratedPairs);
    }
    SetResult r;
    r.spec = sets[k]->spec;
    r.frames = static_cast<int>(sets[k]->frames.size());
    r.render_s = sets[k]->render_s;
    r.seam_robots = sets[k]->forced_seams;
    r.mrt = mrt_runs[k]->result();
    if (o.opencv) {
      r.opencv = cv_runs[k]->result();
      r.has_opencv = true;
    }
    bench.sets.push_back(std::move(r));
  }

  m.load_after = load_average();
  const bool json_stdout = o.json == "-";
  // stdout stays pure JSON when the JSON goes there.
  print_table(json_stdout ? std::cerr : std::cout, bench);
  if (!o.json.empty()) {
    const std::string text = format_json(bench);
    if (json_stdout) {
      std::cout << text << std::endl;
    } else {
      std::ofstream f(o.json);
      f << text << "\n";
      f.close();
      if (!f) {
        std::fprintf(stderr, "mrt-bench: cannot write %s\n", o.json.c_str());
        return 1;
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const ParseResult p = parse_bench_options(std::vector<std::string>(argv + 1, argv + argc));
  if (auto status = mrt::tools::exit_before_run(p.outcome, "mrt-bench", bench_help_text, p.error)) return *status;
  try {
    return run(p.options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrt-bench: %s\n", e.what());
    return 1;
  }
}
