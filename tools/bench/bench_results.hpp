// What one run measured, as plain data shared by the runners and the report.
#pragma once

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "pose_score.hpp"

namespace mrt::bench {

struct Stat {
  double mean = 0, median = 0, min = 0, max = 0;
  int n = 0;
};

inline Stat summarize(std::vector<double> v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  s.min = v.front();
  s.max = v.back();
  return s;
}

struct Throughput {
  int inflight = 1;
  int frames = 0;      // frames tracked over all threads
  double wall_s = 0;   // from the common start to the last thread's end
  double fps = 0;
};

// One tracker's throughput one frame at a time (mrt_track_frame) and with
// submit / collect (two frames in flight), measured in alternating blocks
// of the same frames so that other load on the machine hits both alike.
struct PipelinedThroughput {
  int frames = 0;                 // frames per mode, over all blocks
  double serial_fps = 0;          // mrt_track_frame, one after the other
  double submit_collect_fps = 0;  // mrt_tracker_submit / mrt_tracker_collect
  // The process's CPU time (user + system, every thread: PoCL's and the
  // decoder's) per frame in each mode. Overlap only fills idle cores: with
  // the same CPU time per frame, 2 cores / this is the rate no overlap
  // passes on a machine that is otherwise idle.
  double serial_cpu_ms = 0, submit_collect_cpu_ms = 0;
  double ratio() const { return serial_fps > 0 ? submit_collect_fps / serial_fps : 0; }
};

// The same frames one at a time through mrt_track_frame (uncalibrated,
// one frame) and through mrt_track_cameras (bench_rig.hpp's 2 x 2 rig:
// four views mapped to the field and fused), in alternating blocks.
struct CalibratedThroughput {
  int frames = 0;  // per mode, over all blocks
  double uncalibrated_fps = 0, calibrated_fps = 0;
  double uncalibrated_cpu_ms = 0, calibrated_cpu_ms = 0;  // process CPU per frame
  double uncalibrated_robots = 0, calibrated_robots = 0;  // mean poses per frame
  // The calibrated poses scored in the frame's pixels (each pose's camera
  // offset added): the quadrants' seams cut robots no uncalibrated frame
  // loses, as cameras that abut without overlap would.
  mrt::tools::Summary calibrated_accuracy;
  // Each pair of blocks' frame rate ratio (calibrated / uncalibrated, the
  // pair's two blocks run back to back in alternating order): a burst of
  // other load moves a pair or two, not the median.
  Stat pair_ratio;
  double ratio() const { return uncalibrated_fps > 0 ? calibrated_fps / uncalibrated_fps : 0; }
};

// One frame at a time with an idle pause before each (--paced), the cores
// left to sleep in the pause and kept awake by tools/common/
// core_keep_awake.hpp's threads, in alternating blocks of options.reps
// frames: what a frame at a camera's rate costs against one that follows
// another at once (MrtResult::latency_ms).
struct PacedLatency {
  int pause_ms = 0;
  int frames = 0;            // per mode, over all blocks
  int keep_awake_threads = 0;  // spinning in the awake blocks
  Stat asleep_ms, awake_ms;  // wall time of mrt_track_frame
};

struct MrtResult {
  // Means over the timed frames of mrt_tracker_timings.
  double upload_ms = 0, segment_ms = 0, sobel_ms = 0, detect_ms = 0, compact_ms = 0, readback_ms = 0;
  double cluster_ms = 0, decode_ms = 0, total_ms = 0;
  // Host: the track filter's update on the set's robots (MrtSetRunner), not
  // part of total_ms (mrt_track_frame's own).
  double filter_ms = 0;
  double device_ms() const {
    return upload_ms + segment_ms + sobel_ms + detect_ms + compact_ms + readback_ms;
  }
  Stat latency_ms;  // wall time of mrt_track_frame, one tracker, one frame at a time
  std::vector<Throughput> throughput;
  PipelinedThroughput pipelined;
  bool has_paced = false;  // --paced
  PacedLatency paced;
  bool has_calibrated = false;  // --calibrated
  CalibratedThroughput calibrated;
  double candidates = 0, clusters = 0;  // means per frame
  unsigned flags = 0;                   // MRT_FLAG_* seen on any timed frame
  mrt::tools::Summary accuracy;
};

struct OpenCvResult {
  double debayer_ms = 0, hsv_ms = 0, mask_ms = 0, downscale_ms = 0, sobel_ms = 0, hough_ms = 0,
         decode_ms = 0;
  double segment_ms() const { return debayer_ms + hsv_ms + mask_ms + downscale_ms; }
  Stat total_ms;
  double circles = 0;  // mean per frame
  mrt::tools::Summary accuracy;
};

struct SetResult {
  SetSpec spec;
  int frames = 0;  // distinct rendered frames
  double render_s = 0;
  bool seam_robots = true;  // false when the layout could not force robots onto the camera seams
  MrtResult mrt;
  bool has_opencv = false;
  OpenCvResult opencv;
};

struct MachineInfo {
  std::string device;       // mrt_context_device_name
  std::string library_version;
  unsigned cores = 0;       // std::thread::hardware_concurrency
  int opencv_threads = 0;   // cv::getNumThreads after setting it
  std::string opencv_version;
  std::string pocl_max_pthread_count;  // "" when unset
  std::string mrt_device_env;          // "" when unset
  // 1-minute load averages (/proc/loadavg; -1 where unreadable) before and
  // after the run: other work on the machine skews every time reported.
  double load_before = -1, load_after = -1;
};

struct BenchRun {
  MachineInfo machine;
  BenchOptions options;
  std::vector<SetResult> sets;
};

}  // namespace mrt::bench
