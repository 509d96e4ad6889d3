#include "mrt_runner.hpp"

#include "bench_rig.hpp"
#include "core_keep_awake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <sys/resource.h>

namespace mrt::bench {
namespace {

using Clock = std::chrono::steady_clock;

// CPU time of the whole process so far (every thread), ms.
double process_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// The wall and process CPU time one block of frames took, added up over
// the blocks of one mode of a side-by-side measurement.
struct BlockTimes {
  double wall_s = 0, cpu_ms = 0;
  template <class Block>
  void time(Block&& block) {
    const double c0 = process_cpu_ms();
    const Clock::time_point t0 = Clock::now();
    block();
    wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
    cpu_ms += process_cpu_ms() - c0;
  }
  void add(const BlockTimes& o) {
    wall_s += o.wall_s;
    cpu_ms += o.cpu_ms;
  }
};

// Pair `index` of a side-by-side measurement: `a` then `b` in even pairs,
// `b` then `a` in odd ones, so that a load rising or falling through a pair
// favours each side in turn.
template <class A, class B>
void run_pair(int index, A&& a, B&& b) {
  if (index % 2 == 0) {
    a();
    b();
  } else {
    b();
    a();
  }
}

[[noreturn]] void fail(const std::string& what, mrt_status s) {
  throw std::runtime_error(what + ": " + mrt_status_string(s) + " (" + mrt_last_error() + ")");
}

}  // namespace

struct MrtSetRunner::Worker {
  std::unique_ptr<mrt_tracker, void (*)(mrt_tracker*)> tracker{nullptr, mrt_tracker_destroy};
  // Each thread tracks its own copies, so in-flight frames never share
  // host memory (as frames from separate cameras or grab buffers would not).
  std::vector<std::vector<uint8_t>> frames;
  std::vector<size_t> truth_index;  // which set frame each copy is
  std::vector<mrt_pose> poses;

  void submit(size_t i) {
    const std::vector<uint8_t>& f = frames[i % frames.size()];
    const mrt_status s = mrt_tracker_submit(tracker.get(), f.data(), f.size());
    if (s != MRT_SUCCESS) fail("mrt_tracker_submit", s);
  }
  void collect(size_t& count) {
    const mrt_status s = mrt_tracker_collect(tracker.get(), poses.data(), poses.size(), &count, nullptr);
    if (s != MRT_SUCCESS) fail("mrt_tracker_collect", s);
  }

  void track(size_t i, size_t& count, mrt_frame_info* info) {
    const std::vector<uint8_t>& f = frames[i % frames.size()];
    const mrt_status s =
        mrt_track_frame(tracker.get(), f.data(), f.size(), poses.data(), poses.size(), &count, info);
    if (s != MRT_SUCCESS) fail("mrt_track_frame", s);
  }
};

MrtSetRunner::MrtSetRunner(mrt_context* ctx, const FrameSet& set, const BenchOptions& o)
    : ctx_(ctx), set_(set), options_(o) {
  mrt_params params = params_for(set);
  params.white_balance = o.white_balance ? 1 : 0;
  const int k_max = std::max(1, o.inflight);
  for (int k = 0; k < k_max; ++k) {
    auto w = std::make_unique<Worker>();
    mrt_tracker* t = nullptr;
    const mrt_status s = mrt_tracker_create(ctx, &params, &t);
    if (s != MRT_SUCCESS) fail("mrt_tracker_create (" + set.spec.name() + ")", s);
    w->tracker.reset(t);
    for (size_t i = 0; i < set.frames.size(); ++i) {
      const size_t j = (i + k) % set.frames.size();
      w->frames.push_back(set.frames[j].mosaic);
      w->truth_index.push_back(j);
    }
    w->poses.resize(static_cast<size_t>(params.max_robots));
    workers_.push_back(std::move(w));
  }
  scored_.assign(set.frames.size(), false);
  mrt_filter_params fp;
  mrt_filter_params_default(&fp);
  mrt_filter* f = nullptr;
  const mrt_status fs = mrt_filter_create(&fp, &f);
  if (fs != MRT_SUCCESS) fail("mrt_filter_create", fs);
  filter_.reset(f);
  // Warm-up: first enqueues, first touch of buffers, decoder thread start-up.
  for (auto& w : workers_)
    for (int i = 0; i < o.warmup; ++i) {
      size_t n = 0;
      w->track(static_cast<size_t>(i), n, nullptr);
    }
}

MrtSetRunner::~MrtSetRunner() = default;

void MrtSetRunner::latency_rep(int i) {
  Worker& w = *workers_[0];
  size_t n = 0;
  mrt_frame_info info{};
  const Clock::time_point t0 = Clock::now();
  w.track(static_cast<size_t>(i), n, &info);
  lat_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  mrt_timings tm{};
  const mrt_status s = mrt_tracker_timings(w.tracker.get(), &tm);
  if (s != MRT_SUCCESS) fail("mrt_tracker_timings", s);
  up_.push_back(tm.upload_ms);
  seg_.push_back(tm.segment_ms);
  sob_.push_back(tm.sobel_ms);
  det_.push_back(tm.detect_ms);
  cmp_.push_back(tm.compact_ms);
  rb_.push_back(tm.readback_ms);
  clu_.push_back(tm.cluster_ms);
  dec_.push_back(tm.decode_ms);
  tot_.push_back(tm.total_ms);
  if (filter_poses_.empty()) filter_poses_.assign(w.poses.begin(), w.poses.begin() + std::min(n, w.poses.size()));
  filter_time_s_ += 1.0 / 30;
  const Clock::time_point f0 = Clock::now();
  const mrt_status fs = mrt_filter_update(filter_.get(), filter_poses_.data(), filter_poses_.size(), filter_time_s_);
  filt_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - f0).count());
  if (fs != MRT_SUCCESS) fail("mrt_filter_update", fs);
  cand_ += info.candidates;
  clus_ += info.clusters;
  flags_ |= info.flags;
  // Each distinct frame counts once, so repetitions do not weight the score.
  const size_t fi = static_cast<size_t>(i) % w.frames.size();
  if (!scored_[fi]) {
    scored_[fi] = true;
    std::vector<mrt::tools::ScoredPose> sp;
    for (size_t q = 0; q < std::min(n, w.poses.size()); ++q)
      sp.push_back({w.poses[q].id, w.poses[q].x, w.poses[q].y, w.poses[q].heading, true});
    scorer_.add_frame(set_.frames[w.truth_index[fi]].truth, sp);
  }
}

void MrtSetRunner::measure_throughput() {
  const int reps = options_.reps;
  for (int k = 1; k <= static_cast<int>(workers_.size()); ++k) {
    // All threads start together so the wall time covers K frames in flight.
    std::mutex m;
    std::condition_variable cv;
    bool go = false;
    int ready = 0;
    std::vector<std::string> errors(k);
    std::vector<std::thread> threads;
    for (int t = 0; t < k; ++t)
      threads.emplace_back([&, t] {
        {
          std::unique_lock<std::mutex> lock(m);
          ++ready;
          cv.notify_all();
          cv.wait(lock, [&] { return go; });
        }
        try {
          for (int i = 0; i < reps; ++i) {
            size_t n = 0;
            workers_[t]->track(static_cast<size_t>(i), n, nullptr);
          }
        } catch (const std::exception& e) {
          errors[t] = e.what();
        }
      });
    Clock::time_point start;
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return ready == k; });
      start = Clock::now();
      go = true;
    }
    cv.notify_all();
    for (std::thread& th : threads) th.join();
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    for (const std::string& e : errors)
      if (!e.empty()) throw std::runtime_error("in-flight run, K=" + std::to_string(k) + ": " + e);
    Throughput tp;
    tp.inflight = k;
    tp.frames = k * reps;
    tp.wall_s = wall;
    tp.fps = wall > 0 ? tp.frames / wall : 0;
    throughput_.push_back(tp);
  }
}

void MrtSetRunner::measure_pipelined(int blocks) {
  Worker& w = *workers_[0];
  const size_t reps = static_cast<size_t>(std::max(options_.reps, 1));
  BlockTimes serial, pipelined;
  for (int b = 0; b < blocks; ++b) {
    serial.time([&] {
      for (size_t i = 0; i < reps; ++i) {
        size_t n = 0;
        w.track(i, n, nullptr);
      }
    });
    // The embedder's loop: frame i + 1 goes to the device before frame i
    // is collected (decoded on the host).
    pipelined.time([&] {
      w.submit(0);
      for (size_t i = 0; i < reps; ++i) {
        if (i + 1 < reps) w.submit(i + 1);
        size_t n = 0;
        w.collect(n);
      }
    });
  }
  pipelined_.frames = static_cast<int>(reps) * blocks;
  pipelined_.serial_cpu_ms = serial.cpu_ms / pipelined_.frames;
  pipelined_.submit_collect_cpu_ms = pipelined.cpu_ms / pipelined_.frames;
  pipelined_.serial_fps = serial.wall_s > 0 ? pipelined_.frames / serial.wall_s : 0;
  pipelined_.submit_collect_fps = pipelined.wall_s > 0 ? pipelined_.frames / pipelined.wall_s : 0;
}

void MrtSetRunner::measure_calibrated(int pairs) {
  Worker& w = *workers_[0];
  const QuadrantRig q = quadrant_rig(set_.width, set_.height, set_.radius_px);
  mrt_params params = params_for(set_);
  params.white_balance = options_.white_balance ? 1 : 0;
  params.width = q.tile_width;
  params.height = q.tile_height;
  mrt_tracker* raw = nullptr;
  mrt_status s = mrt_tracker_create(ctx_, &params, &raw);
  if (s != MRT_SUCCESS) fail("mrt_tracker_create (calibrated " + set_.spec.name() + ")", s);
  std::unique_ptr<mrt_tracker, void (*)(mrt_tracker*)> calibrated(raw, mrt_tracker_destroy);
  s = mrt_tracker_set_calibration(calibrated.get(), &q.rig);
  if (s != MRT_SUCCESS) fail("mrt_tracker_set_calibration", s);
  // Each camera's image is its quadrant of the frame, read in place (the
  // frame's stride): no copy the uncalibrated run does not make either.
  const size_t stride = static_cast<size_t>(set_.width);
  const size_t view_bytes = stride * static_cast<size_t>(q.tile_height - 1) + static_cast<size_t>(q.tile_width);
  const size_t strides[4] = {stride, stride, stride, stride}, sizes[4] = {view_bytes, view_bytes, view_bytes, view_bytes};
  auto track_calibrated = [&](size_t i, size_t& n) {
    const std::vector<uint8_t>& f = w.frames[i % w.frames.size()];
    const uint8_t* views[4];
    for (int c = 0; c < 4; ++c)
      views[c] = f.data() + static_cast<size_t>((c / 2) * q.tile_height) * stride +
                 static_cast<size_t>((c % 2) * q.tile_width);
    const mrt_status st =
        mrt_track_cameras(calibrated.get(), views, strides, sizes, 4, w.poses.data(), w.poses.size(), &n, nullptr);
    if (st != MRT_SUCCESS) fail("mrt_track_cameras", st);
  };
  for (int i = 0; i < options_.warmup; ++i) {
    size_t n = 0;
    track_calibrated(static_cast<size_t>(i), n);
  }
  const size_t reps = static_cast<size_t>(std::max(options_.reps, 1));
  BlockTimes plain, calibrated_times;
  double plain_robots = 0, calibrated_robots = 0;
  mrt::tools::Scorer scorer;
  std::vector<bool> scored(w.frames.size(), false);
  auto plain_block = [&] {
    for (size_t i = 0; i < reps; ++i) {
      size_t n = 0;
      w.track(i, n, nullptr);
      plain_robots += static_cast<double>(n);
    }
  };
  // Each distinct frame's poses kept (a copy) and scored after the block.
  std::vector<std::pair<size_t, std::vector<mrt_pose>>> to_score;
  auto calibrated_block = [&] {
    for (size_t i = 0; i < reps; ++i) {
      size_t n = 0;
      track_calibrated(i, n);
      calibrated_robots += static_cast<double>(n);
      const size_t fi = i % w.frames.size();
      if (scored[fi]) continue;
      scored[fi] = true;
      to_score.emplace_back(fi, std::vector<mrt_pose>(w.poses.begin(), w.poses.begin() + std::min(n, w.poses.size())));
    }
  };
  std::vector<double> pair_ratios;
  for (int b = 0; b < pairs; ++b) {
    BlockTimes p, c;
    run_pair(b, [&] { p.time(plain_block); }, [&] { c.time(calibrated_block); });
    plain.add(p);
    calibrated_times.add(c);
    if (c.wall_s > 0) pair_ratios.push_back(p.wall_s / c.wall_s);
    for (const auto& [fi, poses] : to_score) {
      std::vector<mrt::tools::ScoredPose> sp;
      for (const mrt_pose& pose : poses) {
        if (pose.camera < 0 || pose.camera > 3) continue;  // the rig's camera ids are 0..3
        sp.push_back({pose.id, pose.x + static_cast<float>((pose.camera % 2) * q.tile_width),
                      pose.y + static_cast<float>((pose.camera / 2) * q.tile_height), pose.heading, true});
      }
      scorer.add_frame(set_.frames[w.truth_index[fi]].truth, sp);
    }
    to_score.clear();
  }
  CalibratedThroughput& r = calibrated_;
  r.frames = static_cast<int>(reps) * pairs;
  r.pair_ratio = summarize(pair_ratios);
  r.uncalibrated_fps = plain.wall_s > 0 ? r.frames / plain.wall_s : 0;
  r.calibrated_fps = calibrated_times.wall_s > 0 ? r.frames / calibrated_times.wall_s : 0;
  r.uncalibrated_cpu_ms = plain.cpu_ms / r.frames;
  r.calibrated_cpu_ms = calibrated_times.cpu_ms / r.frames;
  r.uncalibrated_robots = plain_robots / r.frames;
  r.calibrated_robots = calibrated_robots / r.frames;
  r.calibrated_accuracy = scorer.summary();
  has_calibrated_ = true;
}

void MrtSetRunner::measure_paced(int pairs, int pause_ms) {
  Worker& w = *workers_[0];
  const size_t reps = static_cast<size_t>(std::max(options_.reps, 1));
  const int threads = mrt::tools::CoreKeepAwake::available_cpus();
  std::vector<double> asleep, awake;
  size_t frame = 0;
  auto paced_block = [&](std::vector<double>& into) {
    for (size_t k = 0; k < reps; ++k, ++frame) {
      std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));
      size_t n = 0;
      const Clock::time_point t0 = Clock::now();
      w.track(frame, n, nullptr);
      into.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  };
  int spinning = 0;
  auto awake_block = [&] {
    const mrt::tools::CoreKeepAwake keep_awake(threads);
    spinning = keep_awake.spinning();
    paced_block(awake);
  };
  for (int b = 0; b < pairs; ++b) run_pair(b, [&] { paced_block(asleep); }, awake_block);
  paced_.pause_ms = pause_ms;
  paced_.frames = static_cast<int>(reps) * pairs;
  paced_.keep_awake_threads = spinning;
  paced_.asleep_ms = summarize(asleep);
  paced_.awake_ms = summarize(awake);
  has_paced_ = true;
}

MrtResult MrtSetRunner::result() const {
  MrtResult r;
  const double reps = std::max<size_t>(lat_.size(), 1);
  r.latency_ms = summarize(lat_);
  r.upload_ms = summarize(up_).mean;
  r.segment_ms = summarize(seg_).mean;
  r.sobel_ms = summarize(sob_).mean;
  r.detect_ms = summarize(det_).mean;
  r.compact_ms = summarize(cmp_).mean;
  r.readback_ms = summarize(rb_).mean;
  r.cluster_ms = summarize(clu_).mean;
  r.decode_ms = summarize(dec_).mean;
  r.total_ms = summarize(tot_).mean;
  r.filter_ms = summarize(filt_).mean;
  r.candidates = cand_ / reps;
  r.clusters = clus_ / reps;
  r.flags = flags_;
  r.accuracy = scorer_.summary();
  r.throughput = throughput_;
  r.pipelined = pipelined_;
  r.has_paced = has_paced_;
  r.paced = paced_;
  r.has_calibrated = has_calibrated_;
  r.calibrated = calibrated_;
  return r;
}

}  // namespace mrt::bench
