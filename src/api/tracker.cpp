// mrt_tracker_*: one frame (or four tiles) in, poses out. Device detection,
// then host clustering and per-robot decoding.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "api/guard.hpp"
#include "api/handles.hpp"
#include "api/params.hpp"
#include "decode/cluster_split.hpp"
#include "decode/decode_all.hpp"
#include "decode/mosaic_source.hpp"
#include "mrt/mrt_cl.h"

namespace {

using Clock = std::chrono::steady_clock;

// An uncalibrated pose's field coordinates (mrt.h: NaN, camera -1).
const float kNoField = std::nanf("");

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The detector and decoder for the tracker's radius_px.
void configure_for_radius(mrt_tracker *t) {
  t->pipeline = mrt::detect::make_frame_detector(*t->runtime, mrt::detection_config(t->params));
  t->second_pipeline.reset();
  t->decoder = mrt::decoder_config(t->params);
  t->decoder.white_balance = &t->white_balance;
  t->link_distance = mrt::effective_cluster_distance(t->params);
}

// Copies the frame (or the tiles) the call was given to a detector.
using Upload = std::function<void(mrt::detect::FrameDetector &)>;

using mrt::FrameResult;

// A cluster of candidates wider than this is taken apart: two touching
// robots lie 2 R apart, and a cloud as wide as the largest ring allowed
// (1.2 R) merges neighbours whose clouds reach towards each other. A ring
// larger than R may be split in parts; each part decodes the same robot, and
// remove_duplicates keeps one.
float split_extent_px(const mrt::decode::DecoderConfig &decoder) { return decoder.radii().nominal; }

// The candidates of the frame uploaded to `detector`: its whole run, or the
// second half of one that enqueue_run started (mrt_tracker_submit).
void detect_candidates(mrt_tracker *t, mrt::detect::FrameDetector &detector, bool enqueued, FrameResult &r) {
  try {
    if (enqueued)
      detector.finish_run(t->raw, r.candidates, r.device);
    else
      detector.run(t->raw, r.candidates, r.device);
  } catch (...) {
    // The upload may still read the caller's frame: let it end before the
    // error reaches a caller who will free that frame.
    clFinish(detector.queue());
    throw;
  }
}

// Clustering and decoding of the candidates in t->raw (found on a grid of
// `step` px) with `decoder`.
void decode_candidates(mrt_tracker *t, int step, const mrt::decode::DecoderConfig &decoder, float link_distance,
                       const mrt::decode::MosaicSource &source, FrameResult &r) {
  const auto t_cluster = Clock::now();
  const std::vector<mrt::decode::Cluster> clusters = mrt::decode::cluster_and_split(
      t->raw, step, link_distance, split_extent_px(decoder), t->decode_pool.get());
  r.cluster_ms = ms_since(t_cluster);
  r.clusters = clusters.size();
  const auto t_decode = Clock::now();
  r.decoded = mrt::decode::decode_all(source, decoder, clusters, *t->decode_pool);
  r.decode_ms = ms_since(t_decode);
}

// Detection, clustering and decoding of one uploaded frame with `detector`
// and `decoder`.
FrameResult detect_and_decode(mrt_tracker *t, mrt::detect::FrameDetector &detector,
                              const mrt::decode::DecoderConfig &decoder, float link_distance,
                              const mrt::decode::MosaicSource &source) {
  FrameResult r;
  detect_candidates(t, detector, false, r);
  decode_candidates(t, detector.config().step, decoder, link_distance, source, r);
  return r;
}

// The frame's per-region gains, before anything reads its colours.
void measure_white_balance(mrt_tracker *t, const mrt::decode::MosaicSource &source) {
  if (!t->params.white_balance) return;
  t->white_balance.gains = mrt::decode::grey_world_gains(source, t->params.bayer, t->white_balance.grid);
}

// The gains of the region furthest from 1 (by the largest |log gain|), as
// floats; 1, 1, 1 when none is corrected.
void report_white_balance(const mrt::decode::WhiteBalance &wb, mrt_frame_info &info) {
  info.white_balanced_regions = uint32_t(wb.corrected_regions());
  mrt::decode::ChannelGains furthest;
  double furthest_off = 0;
  for (const auto &g : wb.gains)
    for (int c = 0; c < 3; ++c) {
      const double off = std::abs(std::log(double(g.of_channel(c)) / mrt::decode::kGainOne));
      if (off > furthest_off) {
        furthest_off = off;
        furthest = g;
      }
    }
  for (int c = 0; c < 3; ++c) info.white_balance_gains[c] = float(furthest.of_channel(c)) / mrt::decode::kGainOne;
}

// radius_px = 0: the frame is tracked at each step of the radius search,
// and the step that finds the most robots (those with a heading) gives
// the radius, the median of their fitted ones. False when no step finds
// any: the tracker waits for a frame with markers in it.
bool estimate_radius(mrt_tracker *t, const Upload &upload, const mrt::decode::MosaicSource &source) {
  size_t best_count = 0;
  std::vector<float> best_radii;
  for (float step : mrt::radius_search_steps(t->params)) {
    mrt_params p = t->params;
    p.radius_px = step;
    p.radius_min_px = p.radius_max_px = 0;
    auto detector = mrt::detect::make_frame_detector(*t->runtime, mrt::detection_config(p));
    upload(*detector);
    detector->set_white_balance(t->white_balance);
    mrt::decode::DecoderConfig decoder = mrt::decoder_config(p);
    decoder.white_balance = &t->white_balance;
    const FrameResult r = detect_and_decode(t, *detector, decoder, mrt::effective_cluster_distance(p), source);
    std::vector<float> radii;
    for (const auto &pose : r.decoded.poses)
      if (!std::isnan(pose.heading)) radii.push_back(pose.radius);
    if (radii.size() > best_count) {
      best_count = radii.size();
      best_radii = std::move(radii);
    }
  }
  if (best_count == 0) return false;
  std::nth_element(best_radii.begin(), best_radii.begin() + best_radii.size() / 2, best_radii.end());
  t->params.radius_px = std::clamp(best_radii[best_radii.size() / 2], MRT_RADIUS_MIN_PX, MRT_RADIUS_MAX_PX);
  if (t->params.downscale) t->params.radius_px = std::max(t->params.radius_px, MRT_RADIUS_MIN_DOWNSCALED_PX);
  t->radius_unknown = false;
  configure_for_radius(t);
  return true;
}

// The flags of a decoded frame, and its poses cut to max_robots (the most
// confident kept), once, so that a report may be written again.
void finalize(const mrt_tracker *t, FrameResult &r) {
  std::vector<mrt::decode::DecodedPose> &found = r.decoded.poses;
  r.flags = r.candidates > uint32_t(t->params.max_candidates) ? MRT_FLAG_CANDIDATES_SATURATED : 0u;
  if (found.size() > size_t(t->params.max_robots)) {
    std::stable_sort(found.begin(), found.end(), [](const auto &a, const auto &b) {
      return a.confidence > b.confidence;
    });
    found.resize(size_t(t->params.max_robots));
    r.flags |= MRT_FLAG_ROBOTS_TRUNCATED;
    // The frame's counts are of the robots reported (info.robots).
    mrt::decode::count_id_outcomes(r.decoded);
  }
}

// The frame the call was given, tracked now: white balance, the radius
// while it is unknown, detection on the tracker's pipeline and decoding.
FrameResult track_now(mrt_tracker *t, const Upload &upload, const mrt::decode::MosaicSource &source) {
  measure_white_balance(t, source);
  FrameResult r;
  if (t->radius_unknown && !estimate_radius(t, upload, source)) {
    r.radius_unknown = true;
    return r;
  }
  upload(*t->pipeline);
  // The pipeline reads this frame now, no longer warm-up's blank one.
  std::vector<uint8_t>().swap(t->warm_up_frame);
  t->pipeline->set_white_balance(t->white_balance);
  r = detect_and_decode(t, *t->pipeline, t->decoder, t->link_distance, source);
  finalize(t, r);
  return r;
}

// Writes one frame's outcome to the caller (poses, count, info) and to the
// tracker (rejections, timings). The frame was tracked with gains `wb`;
// total_ms is the call's wall time (submit to collect for a submitted one).
mrt_status report_frame(mrt_tracker *t, FrameResult &r, const mrt::decode::WhiteBalance &wb, mrt_pose *poses,
                        size_t capacity, size_t *count, mrt_frame_info *info, double total_ms) {
  if (r.radius_unknown) {
    *count = 0;
    if (info) {
      mrt_frame_info out{};
      out.flags = MRT_FLAG_RADIUS_UNKNOWN;
      report_white_balance(wb, out);
      mrt::write_prefix(info, out, t->params.frame_info_size);
    }
    t->rejections.clear();
    t->timings = mrt_timings{};
    t->timings.total_ms = total_ms;
    t->has_timings = true;
    return MRT_SUCCESS;
  }
  std::vector<mrt::decode::DecodedPose> &found = r.decoded.poses;
  const size_t n = found.size();
  // The caller's array takes the most confident robots, reported by id then x.
  if (capacity < n)
    std::stable_sort(found.begin(), found.end(), [](const auto &a, const auto &b) {
      return a.confidence > b.confidence;
    });
  const size_t filled = std::min(capacity, n);
  std::sort(found.begin(), found.begin() + filled, [](const auto &a, const auto &b) {
    return a.id != b.id ? a.id < b.id : a.x < b.x;
  });
  // The caller's poses are pose_size bytes apart (its sizeof(mrt_pose)).
  const size_t pose_size = t->params.pose_size;
  for (size_t i = 0; i < filled; ++i) {
    const auto &f = found[i];
    mrt::write_prefix(reinterpret_cast<char *>(poses) + i * pose_size,
                      mrt_pose{f.x, f.y, f.heading, f.id, f.color, f.confidence, f.radius, kNoField, kNoField,
                               kNoField, -1, 0u},
                      pose_size);
  }
  *count = n;
  if (info) {
    mrt_frame_info out{};
    out.flags = r.flags;
    out.candidates = r.candidates;
    out.clusters = uint32_t(r.clusters);
    out.robots = uint32_t(n);
    std::copy(r.decoded.rejected, r.decoded.rejected + MRT_REJECT_REASONS, out.rejected);
    out.unknown_ids = r.decoded.unknown_ids;
    out.unknown_headings = r.decoded.unknown_headings;
    out.id_conflicts = r.decoded.id_conflicts;
    out.ids_by_elimination = r.decoded.ids_by_elimination;
    out.radius_px = t->params.radius_px;
    report_white_balance(wb, out);
    std::vector<float> radii;
    for (const auto &f : found) radii.push_back(f.radius);
    if (!radii.empty()) {
      std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
      out.radius_median_px = radii[radii.size() / 2];
    }
    mrt::write_prefix(info, out, t->params.frame_info_size);
  }
  t->rejections.clear();
  t->rejections.reserve(r.decoded.rejections.size());
  for (const auto &rej : r.decoded.rejections)
    t->rejections.push_back(
        mrt_rejection{rej.x, rej.y, rej.radius, rej.reason, rej.color == 1 ? MRT_COLOR_BLUE : MRT_COLOR_RED});

  const mrt::detect::DeviceTimes &dt = r.device;
  t->timings = mrt_timings{dt.upload_ms, dt.segment_ms, dt.sobel_ms, dt.detect_ms, dt.compact_ms,
                           dt.readback_ms, r.cluster_ms, r.decode_ms, total_ms};
  // MRT_CAPACITY_TOO_SMALL below still tracked this frame: its timings,
  // rejections and info stand, as the header says.
  t->has_timings = true;
  if (capacity < n)
    return mrt::fail(MRT_CAPACITY_TOO_SMALL, "pose array holds " + std::to_string(capacity) + " but " +
                                                 std::to_string(n) + " robots were found");
  return MRT_SUCCESS;
}

// The part of a call shared by the frame and tile forms, once `upload`
// copies the mosaic to a detector and `source` can read it on the host.
mrt_status track_uploaded(mrt_tracker *t, const Upload &upload, const mrt::decode::MosaicSource &source,
                          mrt_pose *poses, size_t capacity, size_t *count, mrt_frame_info *info,
                          Clock::time_point start) {
  FrameResult r = track_now(t, upload, source);
  return report_frame(t, r, t->white_balance, poses, capacity, count, info, ms_since(start));
}

// A one-frame call on a tracker with submitted frames not yet collected.
mrt_status refuse_if_in_flight(const mrt_tracker *t, const char *fn) {
  if (t->in_flight.empty()) return MRT_SUCCESS;
  return mrt::fail(MRT_FRAMES_IN_FLIGHT, std::string(fn) + ": " + std::to_string(t->in_flight.size()) +
                                             " submitted frame(s) not yet collected: mrt_tracker_collect them first");
}

// Bytes a frame of the tracker's size occupies: stride * (height - 1) + width.
size_t frame_extent(const mrt_params &p) { return size_t(p.stride) * size_t(p.height - 1) + size_t(p.width); }

mrt_status check_frame_size(const char *fn, const mrt_params &p, size_t size) {
  const size_t need = frame_extent(p);
  if (size >= need) return MRT_SUCCESS;
  return mrt::fail(MRT_INVALID_BUFFER_SIZE, std::string(fn) + ": frame has " + std::to_string(size) + " bytes, a " +
                                                std::to_string(p.width) + " x " + std::to_string(p.height) +
                                                " frame with stride " + std::to_string(p.stride) + " needs " +
                                                std::to_string(need));
}

// The detector for a frame submitted now: the tracker's pipeline unless a
// frame in flight still runs on it.
mrt::detect::FrameDetector &free_detector(mrt_tracker *t) {
  bool pipeline_busy = false;
  for (const auto &f : t->in_flight) pipeline_busy = pipeline_busy || f->detector == t->pipeline.get();
  if (!pipeline_busy) return *t->pipeline;
  if (!t->second_pipeline)
    t->second_pipeline = mrt::detect::make_frame_detector(*t->runtime, mrt::detection_config(t->params));
  return *t->second_pipeline;
}

// Moves the oldest frame in flight to the spares.
void retire_oldest(mrt_tracker *t) {
  t->in_flight.front()->detector = nullptr;
  t->spare_frames.push_back(std::move(t->in_flight.front()));
  t->in_flight.pop_front();
}

mrt_status check_outputs(const char *fn, mrt_pose *poses, size_t capacity, size_t *count) {
  if (!count) return mrt::fail(MRT_INVALID_VALUE, std::string(fn) + ": count is NULL");
  *count = 0;
  if (!poses && capacity > 0) return mrt::fail(MRT_INVALID_VALUE, std::string(fn) + ": poses is NULL but capacity > 0");
  return MRT_SUCCESS;
}

}  // namespace

mrt_tracker::~mrt_tracker() {
  for (const auto &f : in_flight)
    if (f->detector) clFinish(f->detector->queue());
}

extern "C" {

mrt_status mrt_track_frame_cl(mrt_tracker *t, cl_mem buffer, size_t offset, mrt_pose *poses, size_t capacity,
                              size_t *count, mrt_frame_info *info) {
  static const char *const kFn = "mrt_track_frame_cl";
  return mrt::guard(kFn, [&] {
    const auto start = Clock::now();
    mrt_status s = check_outputs(kFn, poses, capacity, count);
    if (s != MRT_SUCCESS) return s;
    if (!t) return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": tracker is NULL");
    if (!buffer) return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": buffer is NULL");
    s = refuse_if_in_flight(t, kFn);
    if (s != MRT_SUCCESS) return s;
    cl_context buffer_context = nullptr;
    const cl_int err = clGetMemObjectInfo(buffer, CL_MEM_CONTEXT, sizeof(buffer_context), &buffer_context, nullptr);
    if (err != CL_SUCCESS)
      return mrt::fail(MRT_INVALID_VALUE,
                       std::string(kFn) + ": buffer is not a valid cl_mem (" + mrt::cl::cl_error_name(err) + ")");
    if (buffer_context != t->runtime->context())
      return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": buffer belongs to another cl_context than the tracker's");
    size_t buffer_size = 0;
    mrt::cl::cl_check(clGetMemObjectInfo(buffer, CL_MEM_SIZE, sizeof(buffer_size), &buffer_size, nullptr),
                      "clGetMemObjectInfo(CL_MEM_SIZE)");
    const mrt_params &p = t->params;
    const size_t need = frame_extent(p);
    if (offset > buffer_size || buffer_size - offset < need)
      return mrt::fail(MRT_INVALID_BUFFER_SIZE,
                       std::string(kFn) + ": offset " + std::to_string(offset) + " + stride " +
                           std::to_string(p.stride) + " * (height " + std::to_string(p.height) + " - 1) + width " +
                           std::to_string(p.width) + " passes the buffer's CL_MEM_SIZE " + std::to_string(buffer_size));
    if (!t->transfer_queue) t->transfer_queue = t->runtime->make_queue();
    t->cl_frame_copy.resize(need);
    // Blocking: on the caller's queue this comes after the caller's writes.
    mrt::cl::cl_check(clEnqueueReadBuffer(t->transfer_queue.get(), buffer, CL_TRUE, offset, need,
                                          t->cl_frame_copy.data(), 0, nullptr, nullptr),
                      "read the frame from buffer");
    const uint8_t *frame = t->cl_frame_copy.data();
    const Upload upload = [&](mrt::detect::FrameDetector &d) { d.upload_frame(frame, size_t(p.stride), need); };
    mrt::decode::MosaicSource source(frame, p.width, p.height, size_t(p.stride));
    return track_uploaded(t, upload, source, poses, capacity, count, info, start);
  });
}


mrt_status mrt_tracker_create(mrt_context *ctx, const mrt_params *params, mrt_tracker **out) {
  return mrt::guard("mrt_tracker_create", [&] {
    if (!out) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_create: out is NULL");
    *out = nullptr;
    if (!ctx || !ctx->runtime) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_create: ctx is NULL");
    if (!params) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_create: params is NULL");
    std::string why;
    mrt_params read;
    mrt_status s = mrt::read_params(*params, read, why);
    if (s == MRT_SUCCESS) s = mrt::validate_params(read, why);
    if (s != MRT_SUCCESS) return mrt::fail(s, "mrt_tracker_create: " + why);
    auto t = std::make_unique<mrt_tracker>();
    t->runtime = ctx->runtime;
    t->params = read;
    t->params.stride = mrt::effective_stride(read);
    // The streaming form where the context's program is a streaming
    // binary (an .aocx, or mrt-clc --stream for PoCL): refused, with
    // MRT_INVALID_BINARY, when it was built for other sizes than params.
    const mrt_params &p = t->params;
    t->white_balance.grid = mrt::decode::make_region_grid(p.width, p.height, p.white_balance ? p.white_balance_cols : 1,
                                                          p.white_balance ? p.white_balance_rows : 1);
    t->white_balance.gains.assign(size_t(t->white_balance.grid.count()), mrt::decode::ChannelGains{});
    t->radius_unknown = p.radius_px == 0;
    if (!t->radius_unknown) configure_for_radius(t.get());
    t->decode_pool = std::make_shared<mrt::decode::WorkerPool>(p.decode_threads);
    *out = t.release();
    return MRT_SUCCESS;
  });
}

void mrt_tracker_destroy(mrt_tracker *tracker) { delete tracker; }

mrt_status mrt_tracker_submit(mrt_tracker *t, const uint8_t *frame, size_t size) {
  return mrt::guard("mrt_tracker_submit", [&] {
    const auto start = Clock::now();
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_submit: tracker is NULL");
    if (!frame) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_submit: frame is NULL");
    const mrt_params &p = t->params;
    mrt_status s = check_frame_size("mrt_tracker_submit", p, size);
    if (s != MRT_SUCCESS) return s;
    if (t->in_flight.size() >= MRT_PIPELINE_DEPTH)
      return mrt::fail(MRT_PIPELINE_FULL, "mrt_tracker_submit: " + std::to_string(t->in_flight.size()) +
                                              " frames in flight (MRT_PIPELINE_DEPTH): mrt_tracker_collect one first");
    std::unique_ptr<mrt::SubmittedFrame> f;
    if (t->spare_frames.empty()) {
      f = std::make_unique<mrt::SubmittedFrame>();
    } else {
      f = std::move(t->spare_frames.back());
      t->spare_frames.pop_back();
    }
    const size_t need = frame_extent(p);
    f->frame = frame;
    f->submitted = start;
    f->result = FrameResult{};
    f->detector = nullptr;
    const mrt::decode::MosaicSource source(frame, p.width, p.height, size_t(p.stride));
    const Upload upload = [&](mrt::detect::FrameDetector &d) { d.upload_frame(frame, size_t(p.stride), need); };
    if (t->radius_unknown) {
      // Nothing to overlap with until the radius is known: tracked now,
      // reported by its collect.
      f->result = track_now(t, upload, source);
      f->white_balance = t->white_balance;
    } else {
      f->white_balance.grid = t->white_balance.grid;
      f->white_balance.gains = t->white_balance.gains;
      if (p.white_balance) f->white_balance.gains = mrt::decode::grey_world_gains(source, p.bayer, f->white_balance.grid);
      mrt::detect::FrameDetector &d = free_detector(t);
      try {
        upload(d);
        d.set_white_balance(f->white_balance);
        d.enqueue_run();
      } catch (...) {
        // Nothing may still read the caller's frame when the error reaches it.
        clFinish(d.queue());
        throw;
      }
      if (&d == t->pipeline.get()) std::vector<uint8_t>().swap(t->warm_up_frame);
      f->detector = &d;
    }
    t->in_flight.push_back(std::move(f));
    return MRT_SUCCESS;
  });
}

mrt_status mrt_tracker_collect(mrt_tracker *t, mrt_pose *poses, size_t capacity, size_t *count,
                               mrt_frame_info *info) {
  return mrt::guard("mrt_tracker_collect", [&] {
    mrt_status s = check_outputs("mrt_tracker_collect", poses, capacity, count);
    if (s != MRT_SUCCESS) return s;
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_collect: tracker is NULL");
    if (t->in_flight.empty())
      return mrt::fail(MRT_PIPELINE_EMPTY, "mrt_tracker_collect: no frame submitted and not yet collected");
    mrt::SubmittedFrame &f = *t->in_flight.front();
    if (f.detector) {
      try {
        FrameResult r;
        detect_candidates(t, *f.detector, true, r);
        mrt::decode::DecoderConfig decoder = t->decoder;
        decoder.white_balance = &f.white_balance;
        const mrt_params &p = t->params;
        const mrt::decode::MosaicSource source(f.frame, p.width, p.height, size_t(p.stride));
        decode_candidates(t, f.detector->config().step, decoder, t->link_distance, source, r);
        finalize(t, r);
        f.result = std::move(r);
        f.detector = nullptr;
      } catch (...) {
        // A frame that failed is dropped: the next collect reports the next.
        retire_oldest(t);
        throw;
      }
    }
    s = report_frame(t, f.result, f.white_balance, poses, capacity, count, info, ms_since(f.submitted));
    // Too small an array keeps the frame at the head, to be collected again.
    if (s != MRT_CAPACITY_TOO_SMALL) retire_oldest(t);
    return s;
  });
}

mrt_status mrt_tracker_warm_up(mrt_tracker *t) {
  return mrt::guard("mrt_tracker_warm_up", [&] {
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_warm_up: tracker is NULL");
    mrt_status busy = refuse_if_in_flight(t, "mrt_tracker_warm_up");
    if (busy != MRT_SUCCESS) return busy;
    // A tracker still measuring its radius has no pipeline yet: the
    // detector of its first guess launches the same kernels.
    std::unique_ptr<mrt::detect::FrameDetector> first_guess;
    mrt::detect::FrameDetector *detector = t->pipeline.get();
    if (!detector) {
      mrt_params p = t->params;
      p.radius_px = mrt::radius_search_steps(t->params).front();
      p.radius_min_px = p.radius_max_px = 0;
      first_guess = mrt::detect::make_frame_detector(*t->runtime, mrt::detection_config(p));
      detector = first_guess.get();
    }
    const mrt_params &p = t->params;
    // Blank: no candidates, so nothing reaches the decoder; kept until the
    // next frame's upload, as the device may read it in place (PoCL).
    t->warm_up_frame.assign(size_t(p.stride) * size_t(p.height), 0);
    detector->upload_frame(t->warm_up_frame.data(), size_t(p.stride), t->warm_up_frame.size());
    detector->set_white_balance(t->white_balance);
    std::vector<mrt::detect::RawCandidate> candidates;
    uint32_t total = 0;
    mrt::detect::DeviceTimes times;
    try {
      detector->run(candidates, total, times);
    } catch (...) {
      clFinish(detector->queue());
      throw;
    }
    return MRT_SUCCESS;
  });
}

mrt_status mrt_track_frame(mrt_tracker *t, const uint8_t *frame, size_t size, mrt_pose *poses, size_t capacity,
                           size_t *count, mrt_frame_info *info) {
  return mrt::guard("mrt_track_frame", [&] {
    const auto start = Clock::now();
    mrt_status s = check_outputs("mrt_track_frame", poses, capacity, count);
    if (s != MRT_SUCCESS) return s;
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_frame: tracker is NULL");
    if (!frame) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_frame: frame is NULL");
    s = refuse_if_in_flight(t, "mrt_track_frame");
    if (s != MRT_SUCCESS) return s;
    const mrt_params &p = t->params;
    s = check_frame_size("mrt_track_frame", p, size);
    if (s != MRT_SUCCESS) return s;
    const size_t need = frame_extent(p);
    // The frame's own extent, not the caller's size: a larger buffer is
    // fine, and nothing past the frame is read (nor handed to OpenCL).
    const Upload upload = [&](mrt::detect::FrameDetector &d) { d.upload_frame(frame, size_t(p.stride), need); };
    mrt::decode::MosaicSource source(frame, p.width, p.height, size_t(p.stride));
    return track_uploaded(t, upload, source, poses, capacity, count, info, start);
  });
}

mrt_status mrt_track_tiles(mrt_tracker *t, const uint8_t *const tiles[4], size_t tile_stride, size_t tile_size,
                           mrt_pose *poses, size_t capacity, size_t *count, mrt_frame_info *info) {
  return mrt::guard("mrt_track_tiles", [&] {
    const auto start = Clock::now();
    mrt_status s = check_outputs("mrt_track_tiles", poses, capacity, count);
    if (s != MRT_SUCCESS) return s;
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_tiles: tracker is NULL");
    if (!tiles) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_tiles: tiles is NULL");
    for (int i = 0; i < 4; ++i)
      if (!tiles[i]) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_tiles: tiles[" + std::to_string(i) + "] is NULL");
    s = refuse_if_in_flight(t, "mrt_track_tiles");
    if (s != MRT_SUCCESS) return s;
    const mrt_params &p = t->params;
    const int tw = p.width / 2, th = p.height / 2;
    if (tw % 2 || th % 2)
      return mrt::fail(MRT_INVALID_DIMENSIONS, "mrt_track_tiles: tiles of " + std::to_string(tw) + " x " +
                                                   std::to_string(th) +
                                                   " are odd-sized: the Bayer phase would break at the seams");
    if (tile_stride < size_t(tw))
      return mrt::fail(MRT_INVALID_DIMENSIONS, "mrt_track_tiles: tile_stride " + std::to_string(tile_stride) +
                                                   " < tile width " + std::to_string(tw));
    const size_t need = tile_stride * size_t(th - 1) + size_t(tw);
    if (tile_size < need)
      return mrt::fail(MRT_INVALID_BUFFER_SIZE, "mrt_track_tiles: tiles have " + std::to_string(tile_size) +
                                                    " bytes, need " + std::to_string(need));
    const Upload upload = [&](mrt::detect::FrameDetector &d) { d.upload_tiles(tiles, tile_stride); };
    mrt::decode::MosaicSource source(tiles, p.width, p.height, tile_stride);
    return track_uploaded(t, upload, source, poses, capacity, count, info, start);
  });
}

mrt_status mrt_tracker_rejections(const mrt_tracker *t, mrt_rejection *out, size_t capacity, size_t *count) {
  return mrt::guard("mrt_tracker_rejections", [&] {
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_rejections: tracker is NULL");
    if (!count) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_rejections: count is NULL");
    if (!out && capacity > 0) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_rejections: out is NULL but capacity > 0");
    const size_t n = t->rejections.size();
    *count = n;
    const size_t size = t->params.rejection_size;  // the caller's sizeof(mrt_rejection)
    for (size_t i = 0; i < std::min(n, capacity); ++i)
      mrt::write_prefix(reinterpret_cast<char *>(out) + i * size, t->rejections[i], size);
    if (capacity < n)
      return mrt::fail(MRT_CAPACITY_TOO_SMALL, "mrt_tracker_rejections: the array holds " + std::to_string(capacity) +
                                                   " but " + std::to_string(n) + " clusters were rejected");
    return MRT_SUCCESS;
  });
}

mrt_status mrt_tracker_timings(const mrt_tracker *t, mrt_timings *out) {
  return mrt::guard("mrt_tracker_timings", [&] {
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_timings: tracker is NULL");
    if (!out) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_timings: out is NULL");
    if (!t->has_timings) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_timings: no frame tracked yet");
    mrt::write_prefix(out, t->timings, t->params.timings_size);
    return MRT_SUCCESS;
  });
}

}  // extern "C"
