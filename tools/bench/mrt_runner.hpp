// Times libmrt on one frame set: per-stage means, one-frame latency, and
// throughput with several trackers in flight on one context. Latency is
// measured one repetition at a time so the caller can interleave the sets
// (and the OpenCV baseline): load from elsewhere on the machine then skews
// every set alike instead of whichever ran during it, which keeps the
// ratios between sets meaningful.
#pragma once

#include <memory>
#include <vector>

#include "bench_frames.hpp"
#include "bench_results.hpp"
#include "mrt/mrt.h"

namespace mrt::bench {

class MrtSetRunner {
 public:
  // Creates options.inflight trackers with their own frame copies and runs
  // the warm-up frames. Throws std::runtime_error (with mrt_last_error's
  // text) whenever the library fails, here and below.
  MrtSetRunner(mrt_context* ctx, const FrameSet& set, const BenchOptions& options);
  ~MrtSetRunner();
  MrtSetRunner(const MrtSetRunner&) = delete;
  MrtSetRunner& operator=(const MrtSetRunner&) = delete;

  // Repetition i on the first tracker: wall time, stage times, score.
  void latency_rep(int i);
  // K = 1 .. inflight trackers in their own threads, options.reps frames each.
  void measure_throughput();
  // The first tracker one frame at a time and with submit / collect, side
  // by side: `blocks` alternating blocks of options.reps frames each.
  void measure_pipelined(int blocks);
  // The first tracker's frames one at a time, uncalibrated and through a
  // calibrated tracker of bench_rig.hpp's 2 x 2 rig, side by side:
  // `pairs` pairs of blocks of options.reps frames each, one block of each
  // mode a pair, the pairs in alternating order (A B, B A, ...).
  void measure_calibrated(int pairs);
  // The first tracker one frame at a time, `pause_ms` of idle before each,
  // with the cores left to sleep and kept awake: `pairs` pairs of blocks
  // of options.reps frames, in alternating order.
  void measure_paced(int pairs, int pause_ms);
  MrtResult result() const;

 private:
  struct Worker;
  mrt_context* ctx_;
  const FrameSet& set_;
  BenchOptions options_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<double> lat_, up_, seg_, sob_, det_, cmp_, rb_, clu_, dec_, tot_, filt_;
  // The track filter (mrt_filter_update) on the first frame's poses every
  // repetition, at 30 fps: the set's frames are separate scenes, not a
  // sequence, so the robots stand still, but each update does all of a
  // moving frame's work (predict, gate, assign, update, ID vote).
  std::unique_ptr<mrt_filter, void (*)(mrt_filter*)> filter_{nullptr, mrt_filter_destroy};
  std::vector<mrt_pose> filter_poses_;
  double filter_time_s_ = 0;
  std::vector<bool> scored_;
  mrt::tools::Scorer scorer_;
  double cand_ = 0, clus_ = 0;
  unsigned flags_ = 0;
  std::vector<Throughput> throughput_;
  PipelinedThroughput pipelined_;
  bool has_calibrated_ = false;
  CalibratedThroughput calibrated_;
  bool has_paced_ = false;
  PacedLatency paced_;
};

}  // namespace mrt::bench
