// mrt_tracker_*: one frame (or four tiles) in, poses out. Device detection,
// then host clustering and per-robot decoding.
#include <algorithm>
#include <chrono>
#include <string>

#include "api/guard.hpp"
#include "api/handles.hpp"
#include "api/params.hpp"
#include "decode/cluster_split.hpp"
#include "decode/decode_all.hpp"
#include "decode/mosaic_source.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The part of a call shared by the frame and tile forms, once the mosaic is
// on its way to the device and `source` can read it on the host.
mrt_status track_uploaded(mrt_tracker *t, const mrt::decode::MosaicSource &source, mrt_pose *poses,
                          size_t capacity, size_t *count, mrt_frame_info *info, Clock::time_point start) {
  mrt::detect::DeviceTimes dt;
  uint32_t total = 0;
  try {
    t->pipeline->run(t->raw, total, dt);
  } catch (...) {
    // The upload may still read the caller's frame: let it end before the
    // error reaches a caller who will free that frame.
    clFinish(t->pipeline->queue());
    throw;
  }

  const auto t_cluster = Clock::now();
  const int scale = t->pipeline->config().step;
  std::vector<mrt::decode::Cluster> clusters =
      mrt::decode::cluster_and_split(t->raw, scale, t->link_distance, t->params.radius_px,
                                      t->decode_pool.get());
  const double cluster_ms = ms_since(t_cluster);

  const auto t_decode = Clock::now();
  std::vector<mrt::decode::DecodedPose> found =
      mrt::decode::decode_all(source, t->decoder, clusters, *t->decode_pool);
  const double decode_ms = ms_since(t_decode);

  uint32_t flags = total > uint32_t(t->params.max_candidates) ? MRT_FLAG_CANDIDATES_SATURATED : 0u;
  auto more_confident = [](const mrt::decode::DecodedPose &a, const mrt::decode::DecodedPose &b) {
    return a.confidence > b.confidence;
  };
  if (found.size() > size_t(t->params.max_robots)) {
    std::stable_sort(found.begin(), found.end(), more_confident);
    found.resize(size_t(t->params.max_robots));
    flags |= MRT_FLAG_ROBOTS_TRUNCATED;
  }
  const size_t n = found.size();
  // The caller's array takes the most confident robots, reported by id then x.
  if (capacity < n) std::stable_sort(found.begin(), found.end(), more_confident);
  const size_t filled = std::min(capacity, n);
  std::sort(found.begin(), found.begin() + filled, [](const auto &a, const auto &b) {
    return a.id != b.id ? a.id < b.id : a.x < b.x;
  });
  for (size_t i = 0; i < filled; ++i) {
    const auto &f = found[i];
    poses[i] = mrt_pose{f.x, f.y, f.heading, f.id, f.color, f.confidence};
  }
  *count = n;
  if (info) *info = mrt_frame_info{flags, total, uint32_t(clusters.size()), uint32_t(n)};

  t->timings = mrt_timings{dt.upload_ms, dt.segment_ms, dt.sobel_ms, dt.detect_ms, dt.compact_ms,
                           dt.readback_ms, cluster_ms, decode_ms, ms_since(start)};
  t->has_timings = true;
  if (capacity < n)
    return mrt::fail(MRT_CAPACITY_TOO_SMALL, "pose array holds " + std::to_string(capacity) + " but " +
                                                 std::to_string(n) + " robots were found");
  return MRT_SUCCESS;
}

mrt_status check_outputs(const char *fn, mrt_pose *poses, size_t capacity, size_t *count) {
  if (!count) return mrt::fail(MRT_INVALID_VALUE, std::string(fn) + ": count is NULL");
  *count = 0;
  if (!poses && capacity > 0) return mrt::fail(MRT_INVALID_VALUE, std::string(fn) + ": poses is NULL but capacity > 0");
  return MRT_SUCCESS;
}

}  // namespace

extern "C" {

mrt_status mrt_tracker_create(mrt_context *ctx, const mrt_params *params, mrt_tracker **out) {
  return mrt::guard("mrt_tracker_create", [&] {
    if (!out) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_create: out is NULL");
    *out = nullptr;
    if (!ctx || !ctx->runtime) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_create: ctx is NULL");
    if (!params) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_create: params is NULL");
    std::string why;
    mrt_status s = mrt::validate_params(*params, why);
    if (s != MRT_SUCCESS) return mrt::fail(s, "mrt_tracker_create: " + why);
    auto t = std::make_unique<mrt_tracker>();
    t->ctx = ctx;
    t->params = *params;
    t->params.stride = mrt::effective_stride(*params);
    // The streaming form where the context's program is a streaming
    // binary (an .aocx, or mrt-clc --stream for PoCL): refused, with
    // MRT_INVALID_BINARY, when it was built for other sizes than params.
    t->pipeline = mrt::detect::make_frame_detector(*ctx->runtime, mrt::detection_config(*params));
    t->decoder.radius_px = params->radius_px;
    t->decoder.bayer = params->bayer;
    t->decoder.num_colors = params->num_colors;
    t->link_distance = mrt::effective_cluster_distance(*params);
    t->decode_pool = std::make_unique<mrt::decode::WorkerPool>(params->decode_threads);
    *out = t.release();
    return MRT_SUCCESS;
  });
}

void mrt_tracker_destroy(mrt_tracker *tracker) { delete tracker; }

mrt_status mrt_track_frame(mrt_tracker *t, const uint8_t *frame, size_t size, mrt_pose *poses, size_t capacity,
                           size_t *count, mrt_frame_info *info) {
  return mrt::guard("mrt_track_frame", [&] {
    const auto start = Clock::now();
    mrt_status s = check_outputs("mrt_track_frame", poses, capacity, count);
    if (s != MRT_SUCCESS) return s;
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_frame: tracker is NULL");
    if (!frame) return mrt::fail(MRT_INVALID_VALUE, "mrt_track_frame: frame is NULL");
    const mrt_params &p = t->params;
    const size_t need = size_t(p.stride) * size_t(p.height - 1) + size_t(p.width);
    if (size < need)
      return mrt::fail(MRT_INVALID_BUFFER_SIZE, "mrt_track_frame: frame has " + std::to_string(size) +
                                                    " bytes, a " + std::to_string(p.width) + " x " +
                                                    std::to_string(p.height) + " frame with stride " +
                                                    std::to_string(p.stride) + " needs " + std::to_string(need));
    t->pipeline->upload_frame(frame, size_t(p.stride), size);
    mrt::decode::MosaicSource source(frame, p.width, p.height, size_t(p.stride));
    return track_uploaded(t, source, poses, capacity, count, info, start);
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
    t->pipeline->upload_tiles(tiles, tile_stride);
    mrt::decode::MosaicSource source(tiles, p.width, p.height, tile_stride);
    return track_uploaded(t, source, poses, capacity, count, info, start);
  });
}

mrt_status mrt_tracker_timings(const mrt_tracker *t, mrt_timings *out) {
  if (!t || !out) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_timings: NULL argument");
  if (!t->has_timings) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_timings: no frame tracked yet");
  *out = t->timings;
  return MRT_SUCCESS;
}

}  // extern "C"
