#include "bench_report.hpp"

#include <cstdarg>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "mrt/mrt.h"

namespace mrt::bench {
namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

const SetResult* find_set(const BenchRun& run, int size, int robots) {
  for (const SetResult& s : run.sets)
    if (s.spec.size == size && s.spec.robots == robots) return &s;
  return nullptr;
}

std::optional<Ratio> ratio(const BenchRun& run, const char* what, int size_n, int robots_n, int size_d,
                           int robots_d, double target) {
  const SetResult* n = find_set(run, size_n, robots_n);
  const SetResult* d = find_set(run, size_d, robots_d);
  if (!n || !d || d->mrt.latency_ms.mean <= 0 || d->mrt.device_ms() <= 0) return std::nullopt;
  Ratio r;
  r.what = what;
  r.numerator = n->spec.name();
  r.denominator = d->spec.name();
  r.latency = n->mrt.latency_ms.mean / d->mrt.latency_ms.mean;
  r.device = n->mrt.device_ms() / d->mrt.device_ms();
  r.target = target;
  return r;
}

std::string accuracy_text(const mrt::tools::Summary& s) {
  return fmt("%6.2f %6.2f %6.2f", s.pooled_precision, s.pooled_recall, s.id_accuracy);
}

nlohmann::json accuracy_json(const mrt::tools::Summary& s) {
  nlohmann::json j = {{"frames", s.frames},
                      {"precision", s.pooled_precision},
                      {"recall", s.pooled_recall},
                      {"id_accuracy", s.id_accuracy},
                      {"pos_rms_px", s.pos_rms_px},
                      {"tp", s.tp},
                      {"fp", s.fp},
                      {"fn", s.fn}};
  j["heading_rms_deg"] = s.heading_rms_deg ? nlohmann::json(*s.heading_rms_deg) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json stat_json(const Stat& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"min", s.min}, {"max", s.max}, {"n", s.n}};
}

double speedup(const SetResult& s) {
  return s.has_opencv && s.mrt.latency_ms.mean > 0 ? s.opencv.total_ms.mean / s.mrt.latency_ms.mean : 0;
}

}  // namespace

Ratios compute_ratios(const BenchRun& run) {
  Ratios r;
  r.robots_256_over_64 = ratio(run, "256 robots / 64 robots, 2048x2048", 2048, 256, 2048, 64, 1.3);
  r.size_4096_over_2048 = ratio(run, "4096x4096 / 2048x2048, 64 robots", 4096, 64, 2048, 64, 4.3);
  if (const SetResult* s = find_set(run, 2048, 64)) {
    FpgaComparison f;
    f.set = s->spec.name();
    f.latency_fps = s->mrt.latency_ms.mean > 0 ? 1000.0 / s->mrt.latency_ms.mean : 0;
    for (const Throughput& t : s->mrt.throughput)
      if (t.fps > f.best_fps) {
        f.best_fps = t.fps;
        f.best_inflight = t.inflight;
      }
    r.fpga = f;
  }
  return r;
}

void print_table(std::ostream& out, const BenchRun& run) {
  const MachineInfo& m = run.machine;
  const BenchOptions& o = run.options;
  out << "mrt-bench, libmrt " << m.library_version << "\n";
  out << "device:  " << m.device << "\n";
  out << fmt("machine: %u cores; OpenCV %s with %d threads; POCL_MAX_PTHREAD_COUNT %s; MRT_DEVICE %s\n", m.cores,
             m.opencv_version.c_str(), m.opencv_threads,
             m.pocl_max_pthread_count.empty() ? "unset" : m.pocl_max_pthread_count.c_str(),
             m.mrt_device_env.empty() ? "unset" : m.mrt_device_env.c_str());
  out << fmt("load:    %.2f before, %.2f after (1-minute load average)\n", m.load_before, m.load_after);
  out << fmt("run:     %d timed frames per measurement after %d warm-up, %d distinct frames per set, seed %llu\n\n",
             o.reps, o.warmup, o.frames, o.seed);

  out << "mrt: per-stage means (ms; device stages from OpenCL profiling events, host stages from a steady clock;\n"
         "     filter: mrt_filter_update on the set's robots, after the frame and not in its latency)\n";
  out << fmt("%-11s %6s %7s %6s %6s %7s %8s %7s %7s %6s %6s | %7s %7s %7s\n", "set", "upload", "segment", "sobel",
             "detect", "compact", "readback", "device", "cluster", "decode", "filter", "lat.avg", "lat.med",
             "lat.max");
  for (const SetResult& s : run.sets) {
    const MrtResult& r = s.mrt;
    out << fmt("%-11s %6.2f %7.2f %6.2f %6.2f %7.2f %8.2f %7.2f %7.2f %6.2f %6.3f | %7.2f %7.2f %7.2f\n",
               s.spec.name().c_str(), r.upload_ms, r.segment_ms, r.sobel_ms, r.detect_ms, r.compact_ms,
               r.readback_ms, r.device_ms(), r.cluster_ms, r.decode_ms, r.filter_ms, r.latency_ms.mean,
               r.latency_ms.median, r.latency_ms.max);
  }

  for (const SetResult& s : run.sets)
    if (!s.seam_robots)
      out << "  (" << s.spec.name() << ": the renderer could not force robots onto the camera seams; laid out without)\n";
  out << "\nmrt: throughput (frames/s, K trackers on one context, one thread each) and accuracy (%)\n";
  std::string head = fmt("%-11s", "set");
  const size_t k_max = run.sets.empty() ? 0 : run.sets.front().mrt.throughput.size();
  for (size_t k = 0; k < k_max; ++k) head += fmt(" %8s", ("fps K=" + std::to_string(k + 1)).c_str());
  out << head << fmt(" %9s %7s %6s %6s %6s %7s %7s %s\n", "1/lat", "cand", "P", "R", "ID", "pos.rms", "hd.rms",
                     "flags");
  for (const SetResult& s : run.sets) {
    const MrtResult& r = s.mrt;
    std::string line = fmt("%-11s", s.spec.name().c_str());
    for (const Throughput& t : r.throughput) line += fmt(" %8.1f", t.fps);
    line += fmt(" %9.1f %7.0f %s %7.3f %7.3f %s\n", r.latency_ms.mean > 0 ? 1000.0 / r.latency_ms.mean : 0.0,
                r.candidates, accuracy_text(r.accuracy).c_str(), r.accuracy.pos_rms_px,
                r.accuracy.heading_rms_deg.value_or(-1), r.flags ? fmt("0x%x", r.flags).c_str() : "-");
    out << line;
  }

  out << "\nmrt: one tracker, one frame at a time (mrt_track_frame) vs submit/collect (two frames in flight:\n"
         "     the next frame on the device while the host decodes this one), alternating blocks (frames/s)\n";
  out << "     and the process's CPU time per frame in each (ms, all threads: what no overlap can hide)\n";
  out << fmt("%-11s %7s %13s %14s %6s | %9s %9s\n", "set", "frames", "one-at-a-time", "submit/collect", "ratio",
             "cpu.one", "cpu.s/c");
  for (const SetResult& s : run.sets) {
    const PipelinedThroughput& p = s.mrt.pipelined;
    out << fmt("%-11s %7d %13.1f %14.1f %6.2f | %9.2f %9.2f\n", s.spec.name().c_str(), p.frames, p.serial_fps,
               p.submit_collect_fps, p.ratio(), p.serial_cpu_ms, p.submit_collect_cpu_ms);
  }

  bool any_paced = false;
  for (const SetResult& s : run.sets) any_paced |= s.mrt.has_paced;
  if (any_paced) {
    out << "\nmrt: one frame at a time after an idle pause (--paced), the cores left to sleep in it vs kept\n"
           "     awake by idle-priority spinning threads (mrt-live --keep-awake), alternating blocks: latency\n"
           "     (ms, mean and median), and against back to back (the latency table's mean)\n";
    out << fmt("%-11s %6s %7s %7s | %8s %8s | %8s %8s | %7s | %6s %6s\n", "set", "pause", "frames", "threads",
               "asleep", "med", "awake", "med", "b2b", "asleep", "awake");
    for (const SetResult& s : run.sets) {
      if (!s.mrt.has_paced) continue;
      const PacedLatency& p = s.mrt.paced;
      const double b2b = s.mrt.latency_ms.mean;
      out << fmt("%-11s %6d %7d %7d | %8.2f %8.2f | %8.2f %8.2f | %7.2f | %5.2fx %5.2fx\n", s.spec.name().c_str(),
                 p.pause_ms, p.frames, p.keep_awake_threads, p.asleep_ms.mean, p.asleep_ms.median, p.awake_ms.mean,
                 p.awake_ms.median, b2b, b2b > 0 ? p.asleep_ms.mean / b2b : 0, b2b > 0 ? p.awake_ms.mean / b2b : 0);
    }
  }

  bool any_calibrated = false;
  for (const SetResult& s : run.sets) any_calibrated |= s.mrt.has_calibrated;
  if (any_calibrated) {
    out << "\nmrt: the same frames uncalibrated (mrt_track_frame) vs through a calibrated 2 x 2 rig of pinhole\n"
           "     cameras, one per quadrant (mrt_track_cameras: field mapping and fusion), pairs of blocks in\n"
           "     alternating order (frames/s over all pairs; the ratio's median, min and max over the pairs),\n"
           "     CPU time per frame (ms), robots per frame, and the calibrated poses' accuracy (%)\n";
    out << fmt("%-11s %7s %8s %8s %6s %6s %11s | %9s %9s | %6s %6s | %6s %6s %6s\n", "set", "frames", "uncal",
               "calib", "ratio", "r.med", "r.range", "cpu.uncal", "cpu.calib", "n.unc", "n.cal", "P", "R", "ID");
    for (const SetResult& s : run.sets) {
      if (!s.mrt.has_calibrated) continue;
      const CalibratedThroughput& c = s.mrt.calibrated;
      out << fmt("%-11s %7d %8.1f %8.1f %6.3f %6.3f %5.3f-%5.3f | %9.2f %9.2f | %6.1f %6.1f | %s\n",
                 s.spec.name().c_str(), c.frames, c.uncalibrated_fps, c.calibrated_fps, c.ratio(), c.pair_ratio.median,
                 c.pair_ratio.min, c.pair_ratio.max, c.uncalibrated_cpu_ms, c.calibrated_cpu_ms,
                 c.uncalibrated_robots, c.calibrated_robots, accuracy_text(c.calibrated_accuracy).c_str());
    }
  }

  bool any_cv = false;
  for (const SetResult& s : run.sets) any_cv |= s.has_opencv;
  if (any_cv) {
    out << "\nOpenCV on the CPU, same frames and threads: per-stage means (ms), accuracy (%), mrt speed-up "
           "(OpenCV ms / mrt latency ms)\n";
    out << fmt("%-11s %7s %6s %6s %6s %6s %7s %6s | %7s %7s | %6s %6s %6s | %7s %6s %6s %6s\n", "set", "debayer",
               "hsv", "mask", "down", "sobel", "hough", "decode", "cv.avg", "mrt.avg", "cv.P", "cv.R", "cv.ID",
               "speedup", "P", "R", "ID");
    for (const SetResult& s : run.sets) {
      if (!s.has_opencv) continue;
      const OpenCvResult& c = s.opencv;
      out << fmt("%-11s %7.2f %6.2f %6.2f %6.2f %6.2f %7.2f %6.2f | %7.2f %7.2f | %s | %6.1fx %s\n",
                 s.spec.name().c_str(), c.debayer_ms, c.hsv_ms, c.mask_ms, c.downscale_ms, c.sobel_ms, c.hough_ms,
                 c.decode_ms, c.total_ms.mean, s.mrt.latency_ms.mean, accuracy_text(c.accuracy).c_str(),
                 speedup(s), accuracy_text(s.mrt.accuracy).c_str());
    }
  }

  const Ratios rt = compute_ratios(run);
  out << "\nTargets\n";
  for (const std::optional<Ratio>* r : {&rt.robots_256_over_64, &rt.size_4096_over_2048}) {
    if (!*r) continue;
    const Ratio& x = **r;
    out << fmt("  %-36s latency %.2f (device stages %.2f), target <= %.1f: %s\n", x.what.c_str(), x.latency, x.device,
               x.target, x.pass() ? "met" : "NOT met");
  }
  if (!rt.robots_256_over_64) out << "  256/64 robots ratio: needs sets 2048x256 and 2048x64\n";
  if (!rt.size_4096_over_2048) out << "  4096/2048 size ratio: needs sets 4096x64 and 2048x64\n";
  if (rt.fpga)
    out << fmt("  %-36s %.1f fps one frame at a time, %.1f fps with %d in flight; reference FPGA %.0f fps "
               "(%.2fx)\n",
               "2048x2048, 64 robots vs FPGA", rt.fpga->latency_fps, rt.fpga->best_fps, rt.fpga->best_inflight,
               rt.fpga->reference_fps, rt.fpga->best_fps / rt.fpga->reference_fps);
  else
    out << "  FPGA comparison: needs set 2048x64\n";
}

std::string format_json(const BenchRun& run) {
  using nlohmann::json;
  const MachineInfo& m = run.machine;
  const BenchOptions& o = run.options;
  json j;
  j["tool"] = "mrt-bench";
  j["library_version"] = m.library_version;
  j["machine"] = {{"device", m.device},
                  {"cores", m.cores},
                  {"opencv_version", m.opencv_version},
                  {"opencv_threads", m.opencv_threads},
                  {"pocl_max_pthread_count", m.pocl_max_pthread_count.empty() ? json(nullptr)
                                                                              : json(m.pocl_max_pthread_count)},
                  {"mrt_device_env", m.mrt_device_env.empty() ? json(nullptr) : json(m.mrt_device_env)},
                  {"load_before", m.load_before},
                  {"load_after", m.load_after}};
  j["options"] = {{"reps", o.reps},         {"warmup", o.warmup}, {"frames", o.frames},
                  {"inflight", o.inflight}, {"seed", o.seed},     {"opencv", o.opencv},
                  {"quick", o.quick},       {"device", o.device}, {"calibrated", o.calibrated},
                  {"paced_ms", o.paced_ms}};
  json sets = json::array();
  for (const SetResult& s : run.sets) {
    const MrtResult& r = s.mrt;
    json tp = json::array();
    for (const Throughput& t : r.throughput)
      tp.push_back({{"inflight", t.inflight}, {"frames", t.frames}, {"wall_s", t.wall_s}, {"fps", t.fps}});
    json js = {{"name", s.spec.name()},
               {"size", s.spec.size},
               {"robots", s.spec.robots},
               {"colors", s.spec.two_colors ? 2 : 1},
               {"frames", s.frames},
               {"render_s", s.render_s},
               {"seam_robots", s.seam_robots}};
    js["mrt"] = {{"stages_ms",
                  {{"upload", r.upload_ms},
                   {"segment", r.segment_ms},
                   {"sobel", r.sobel_ms},
                   {"detect", r.detect_ms},
                   {"compact", r.compact_ms},
                   {"readback", r.readback_ms},
                   {"cluster", r.cluster_ms},
                   {"decode", r.decode_ms},
                   {"filter", r.filter_ms},
                   {"total", r.total_ms}}},
                 {"device_ms", r.device_ms()},
                 {"latency_ms", stat_json(r.latency_ms)},
                 {"throughput", tp},
                 {"pipelined",
                  {{"frames", r.pipelined.frames},
                   {"one_at_a_time_fps", r.pipelined.serial_fps},
                   {"submit_collect_fps", r.pipelined.submit_collect_fps},
                   {"ratio", r.pipelined.ratio()},
                   {"one_at_a_time_cpu_ms", r.pipelined.serial_cpu_ms},
                   {"submit_collect_cpu_ms", r.pipelined.submit_collect_cpu_ms}}},
                 {"candidates", r.candidates},
                 {"clusters", r.clusters},
                 {"flags", r.flags},
                 {"accuracy", accuracy_json(r.accuracy)}};
    if (r.has_paced) {
      const PacedLatency& p = r.paced;
      js["mrt"]["paced"] = {{"pause_ms", p.pause_ms},
                            {"frames", p.frames},
                            {"keep_awake_threads", p.keep_awake_threads},
                            {"asleep_ms", stat_json(p.asleep_ms)},
                            {"awake_ms", stat_json(p.awake_ms)}};
    }
    if (r.has_calibrated) {
      const CalibratedThroughput& c = r.calibrated;
      js["mrt"]["calibrated"] = {{"frames", c.frames},
                                 {"uncalibrated_fps", c.uncalibrated_fps},
                                 {"calibrated_fps", c.calibrated_fps},
                                 {"pair_ratio", {{"median", c.pair_ratio.median},
                                                 {"min", c.pair_ratio.min},
                                                 {"max", c.pair_ratio.max},
                                                 {"pairs", c.pair_ratio.n}}},
                                 {"ratio", c.ratio()},
                                 {"uncalibrated_cpu_ms", c.uncalibrated_cpu_ms},
                                 {"calibrated_cpu_ms", c.calibrated_cpu_ms},
                                 {"uncalibrated_robots", c.uncalibrated_robots},
                                 {"calibrated_robots", c.calibrated_robots},
                                 {"calibrated_accuracy", accuracy_json(c.calibrated_accuracy)}};
    }
    if (s.has_opencv) {
      const OpenCvResult& c = s.opencv;
      js["opencv"] = {{"stages_ms",
                       {{"debayer", c.debayer_ms},
                        {"hsv", c.hsv_ms},
                        {"mask", c.mask_ms},
                        {"downscale", c.downscale_ms},
                        {"segment", c.segment_ms()},
                        {"sobel", c.sobel_ms},
                        {"hough", c.hough_ms},
                        {"decode", c.decode_ms}}},
                      {"total_ms", stat_json(c.total_ms)},
                      {"circles", c.circles},
                      {"accuracy", accuracy_json(c.accuracy)}};
      js["speedup"] = speedup(s);
    } else {
      js["opencv"] = nullptr;
      js["speedup"] = nullptr;
    }
    sets.push_back(js);
  }
  j["sets"] = sets;

  const Ratios rt = compute_ratios(run);
  auto ratio_json = [](const std::optional<Ratio>& r) -> json {
    if (!r) return nullptr;
    return {{"numerator", r->numerator}, {"denominator", r->denominator}, {"latency", r->latency},
            {"device", r->device},       {"target", r->target},           {"met", r->pass()}};
  };
  j["ratios"] = {{"robots_256_over_64", ratio_json(rt.robots_256_over_64)},
                 {"size_4096_over_2048", ratio_json(rt.size_4096_over_2048)}};
  if (rt.fpga)
    j["ratios"]["fpga"] = {{"set", rt.fpga->set},
                           {"latency_fps", rt.fpga->latency_fps},
                           {"best_fps", rt.fpga->best_fps},
                           {"best_inflight", rt.fpga->best_inflight},
                           {"reference_fps", rt.fpga->reference_fps}};
  else
    j["ratios"]["fpga"] = nullptr;
  return j.dump();
}

}  // namespace mrt::bench
