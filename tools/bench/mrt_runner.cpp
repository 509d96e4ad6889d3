#include "mrt_runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace mrt::bench {
namespace {

using Clock = std::chrono::steady_clock;
using TrackerPtr = std::unique_ptr<mrt_tracker, void (*)(mrt_tracker*)>;

[[noreturn]] void fail(const std::string& what, mrt_status s) {
  throw std::runtime_error(what + ": " + mrt_status_string(s) + " (" + mrt_last_error() + ")");
}

struct Worker {
  TrackerPtr tracker{nullptr, mrt_tracker_destroy};
  // Each thread tracks its own copies, so in-flight frames never share
  // host memory (as frames from separate cameras or grab buffers would not).
  std::vector<std::vector<uint8_t>> frames;
  std::vector<size_t> truth_index;  // which set frame each copy is
  std::vector<mrt_pose> poses;
};

void track(Worker& w, size_t i, size_t& count, mrt_frame_info* info) {
  const std::vector<uint8_t>& f = w.frames[i % w.frames.size()];
  const mrt_status s =
      mrt_track_frame(w.tracker.get(), f.data(), f.size(), w.poses.data(), w.poses.size(), &count, info);
  if (s != MRT_SUCCESS) fail("mrt_track_frame", s);
}

}  // namespace

MrtResult run_mrt_set(mrt_context* ctx, const FrameSet& set, const BenchOptions& o) {
  const mrt_params params = params_for(set);
  const int k_max = std::max(1, o.inflight);
  std::vector<Worker> workers(k_max);
  for (int k = 0; k < k_max; ++k) {
    Worker& w = workers[k];
    mrt_tracker* t = nullptr;
    const mrt_status s = mrt_tracker_create(ctx, &params, &t);
    if (s != MRT_SUCCESS) fail("mrt_tracker_create (" + set.spec.name() + ")", s);
    w.tracker.reset(t);
    for (size_t i = 0; i < set.frames.size(); ++i) {
      const size_t j = (i + k) % set.frames.size();
      w.frames.push_back(set.frames[j].mosaic);
      w.truth_index.push_back(j);
    }
    w.poses.resize(static_cast<size_t>(params.max_robots));
  }

  // Warm-up: first enqueues, first-touch of buffers, decoder thread start-up.
  for (Worker& w : workers)
    for (int i = 0; i < o.warmup; ++i) {
      size_t n = 0;
      track(w, static_cast<size_t>(i), n, nullptr);
    }

  MrtResult r;
  Worker& w0 = workers[0];
  std::vector<double> lat, up, seg, sob, det, cmp, rb, clu, dec, tot;
  std::vector<bool> scored(w0.frames.size(), false);
  mrt::tools::Scorer scorer;
  double cand = 0, clus = 0;
  for (int i = 0; i < o.reps; ++i) {
    size_t n = 0;
    mrt_frame_info info{};
    const Clock::time_point t0 = Clock::now();
    track(w0, static_cast<size_t>(i), n, &info);
    lat.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    mrt_timings tm{};
    const mrt_status s = mrt_tracker_timings(w0.tracker.get(), &tm);
    if (s != MRT_SUCCESS) fail("mrt_tracker_timings", s);
    up.push_back(tm.upload_ms);
    seg.push_back(tm.segment_ms);
    sob.push_back(tm.sobel_ms);
    det.push_back(tm.detect_ms);
    cmp.push_back(tm.compact_ms);
    rb.push_back(tm.readback_ms);
    clu.push_back(tm.cluster_ms);
    dec.push_back(tm.decode_ms);
    tot.push_back(tm.total_ms);
    cand += info.candidates;
    clus += info.clusters;
    r.flags |= info.flags;
    // Each distinct frame counts once, so repetitions do not weight the score.
    const size_t fi = static_cast<size_t>(i) % w0.frames.size();
    if (!scored[fi]) {
      scored[fi] = true;
      std::vector<mrt::tools::ScoredPose> sp;
      for (size_t q = 0; q < std::min(n, w0.poses.size()); ++q)
        sp.push_back({w0.poses[q].id, w0.poses[q].x, w0.poses[q].y, w0.poses[q].heading, true});
      scorer.add_frame(set.frames[w0.truth_index[fi]].truth, sp);
    }
  }
  r.latency_ms = summarize(lat);
  r.upload_ms = summarize(up).mean;
  r.segment_ms = summarize(seg).mean;
  r.sobel_ms = summarize(sob).mean;
  r.detect_ms = summarize(det).mean;
  r.compact_ms = summarize(cmp).mean;
  r.readback_ms = summarize(rb).mean;
  r.cluster_ms = summarize(clu).mean;
  r.decode_ms = summarize(dec).mean;
  r.total_ms = summarize(tot).mean;
  r.candidates = cand / o.reps;
  r.clusters = clus / o.reps;
  r.accuracy = scorer.summary();

  for (int k = 1; k <= k_max; ++k) {
    // All threads start together so the wall time covers K frames in flight.
    std::mutex m;
    std::condition_variable cv;
    bool go = false;
    std::atomic<int> ready{0};
    std::vector<std::string> errors(k);
    std::vector<std::thread> threads;
    Clock::time_point start;
    for (int t = 0; t < k; ++t)
      threads.emplace_back([&, t] {
        {
          std::unique_lock<std::mutex> lock(m);
          ++ready;
          cv.notify_all();
          cv.wait(lock, [&] { return go; });
        }
        try {
          for (int i = 0; i < o.reps; ++i) {
            size_t n = 0;
            track(workers[t], static_cast<size_t>(i), n, nullptr);
          }
        } catch (const std::exception& e) {
          errors[t] = e.what();
        }
      });
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return ready.load() == k; });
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
    tp.frames = k * o.reps;
    tp.wall_s = wall;
    tp.fps = wall > 0 ? tp.frames / wall : 0;
    r.throughput.push_back(tp);
  }
  return r;
}

}  // namespace mrt::bench
