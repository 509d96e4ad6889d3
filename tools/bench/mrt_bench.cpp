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
#include "bench_report.hpp"
#include "bench_results.hpp"
#include "mrt/mrt.h"
#include "mrt_runner.hpp"
#include "opencv_baseline.hpp"

using namespace mrt::bench;

namespace {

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

  for (const SetSpec& spec : o.sets) {
    std::fprintf(stderr, "mrt-bench: %s: rendering %d frames\n", spec.name().c_str(), o.frames);
    const FrameSet set = render_frame_set(spec, o.frames, o.seed);
    SetResult r;
    r.spec = spec;
    r.frames = static_cast<int>(set.frames.size());
    r.render_s = set.render_s;
    r.seam_robots = set.forced_seams;
    std::fprintf(stderr, "mrt-bench: %s: mrt, %d reps, K = 1..%d in flight\n", spec.name().c_str(), o.reps,
                 o.inflight);
    r.mrt = run_mrt_set(ctx.get(), set, o);
    if (o.opencv) {
      std::fprintf(stderr, "mrt-bench: %s: OpenCV, %d reps\n", spec.name().c_str(), o.reps);
      r.opencv = run_opencv_set(set, o, threads);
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
  if (p.outcome == ParseOutcome::kHelp) {
    std::cout << bench_help_text();
    return 0;
  }
  if (p.outcome == ParseOutcome::kError) {
    std::fprintf(stderr, "mrt-bench: %s\n", p.error.c_str());
    return 2;
  }
  try {
    return run(p.options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrt-bench: %s\n", e.what());
    return 1;
  }
}
