// mrt_tracker_set_calibration and mrt_track_cameras: one frame per
// calibrated camera, each tracked as its own view by its own tracker, every
// ring mapped to the field (src/field/), robots in overlaps merged.
#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <map>
#include <string>

#include "api/calibrated_rig.hpp"
#include "api/guard.hpp"
#include "api/handles.hpp"
#include "api/params.hpp"
#include "field/overlap_fusion.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// The params of camera i's tracker: the tracker's own, for its image and
// the ring radius its calibration predicts, with this library's struct
// sizes (its poses are read here, not by the caller).
mrt_params camera_params(const mrt_params &base, const mrt::field::FieldCamera &camera) {
  mrt_params p = base;
  p.struct_size = sizeof(mrt_params);
  p.pose_size = sizeof(mrt_pose);
  p.frame_info_size = sizeof(mrt_frame_info);
  p.rejection_size = sizeof(mrt_rejection);
  p.timings_size = sizeof(mrt_timings);
  p.width = camera.width;
  p.height = camera.height;
  p.stride = 0;
  p.radius_px = float(camera.expected_radius_px());
  return p;
}

// Camera i's tracker, decoding on the rig tracker's threads (made with a
// pool of the calling thread alone, so that it starts none of its own).
mrt_status make_camera_tracker(const mrt_tracker &rig_tracker, const mrt_params &p, mrt::TrackerPtr &out) {
  mrt_context ctx{rig_tracker.runtime};
  mrt_params own = p;
  own.decode_threads = 1;
  mrt_tracker *t = nullptr;
  const mrt_status s = mrt_tracker_create(&ctx, &own, &t);
  out.reset(t);
  if (s == MRT_SUCCESS) t->decode_pool = rig_tracker.decode_pool;
  return s;
}

// Records a failed call's message in `c` (the status says what failed if
// even the message cannot be kept).
void keep_error(mrt::CameraFrameResult &c) noexcept {
  try {
    c.error = mrt_last_error();
  } catch (...) {
  }
}

// Every camera's frame into seen[], on this thread: each camera's detection
// is submitted to the device first, then each is collected (decoded) in
// turn, so the host decodes camera i while the device detects the cameras
// after it. Every submitted frame is collected, on failure too: no camera's
// tracker keeps a frame in flight past the call. (One thread per camera
// instead, three started per call, took 9-13 % more CPU a frame than one
// tracker on the same 2048 x 2048 frame and 27-33 % more at 1024 x 1024,
// against 5-6 % and 10-21 % this way; mrt-bench --calibrated, run
// alternately with it.)
void track_cameras_pipelined(std::vector<mrt::TrackerPtr> &trackers, const uint8_t *const frames[],
                             const size_t sizes[], std::vector<mrt::CameraFrameResult> &seen) noexcept {
  size_t submitted = 0;
  for (; submitted < seen.size(); ++submitted) {
    mrt::CameraFrameResult &c = seen[submitted];
    c.status = mrt_tracker_submit(trackers[submitted].get(), frames[submitted], sizes[submitted]);
    if (c.status != MRT_SUCCESS) {
      keep_error(c);
      break;
    }
  }
  for (size_t i = 0; i < submitted; ++i) {
    mrt::CameraFrameResult &c = seen[i];
    c.status = mrt_tracker_collect(trackers[i].get(), c.poses.data(), c.poses.size(), &c.count, &c.info);
    // c.poses holds max_robots, the most a tracker reports (finalize()), so
    // a collect takes its frame whole; the caller still checks that none
    // stayed in flight.
    if (c.status != MRT_SUCCESS) keep_error(c);
  }
}

float wrapped(double heading) { return float(heading <= -M_PI ? heading + 2 * M_PI : heading); }

// unique_ids across cameras. Each camera's tracker keeps an ID on one robot
// of its own view, and the overlap fusion merges one robot's sightings; two
// robots at two places of the field that still share an ID were read so by
// two cameras, one of them wrongly. The cameras' ID evidence is not
// comparable here (each decoder's own), so neither keeps it: a wrong ID is
// worse than an unknown one, and a track's ID votes recover it next frames.
// Returns how many poses lost their ID.
uint32_t clear_ids_held_twice(std::vector<mrt_pose> &poses) {
  std::map<int, std::vector<size_t>> holders;
  for (size_t i = 0; i < poses.size(); ++i)
    if (poses[i].id != MRT_ID_UNKNOWN) holders[poses[i].id].push_back(i);
  uint32_t cleared = 0;
  for (const auto &held : holders) {
    const std::vector<size_t> &claim = held.second;
    if (claim.size() < 2) continue;
    for (size_t i : claim) poses[i].id = MRT_ID_UNKNOWN;
    cleared += uint32_t(claim.size());
  }
  return cleared;
}

}  // namespace

extern "C" {

mrt_status mrt_tracker_set_calibration(mrt_tracker *t, const mrt_rig_calibration *rig) {
  return mrt::guard("mrt_tracker_set_calibration", [&] {
    if (!t) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_set_calibration: tracker is NULL");
    if (!rig) return mrt::fail(MRT_INVALID_VALUE, "mrt_tracker_set_calibration: rig is NULL");
    auto calibrated = std::make_shared<mrt::CalibratedRig>();
    std::string why;
    mrt_status s = mrt::read_rig_calibration(*rig, *calibrated, why);
    if (s != MRT_SUCCESS) return mrt::fail(s, "mrt_tracker_set_calibration: " + why);
    for (size_t i = 0; i < calibrated->cameras.size(); ++i) {
      const mrt_params p = camera_params(t->params, calibrated->cameras[i]);
      mrt::TrackerPtr tracker;
      s = make_camera_tracker(*t, p, tracker);
      if (s != MRT_SUCCESS)
        return mrt::fail(s, "mrt_tracker_set_calibration: cameras[" + std::to_string(i) + "] (rings of " +
                                std::to_string(p.radius_px) + " px predicted): " + mrt_last_error());
      calibrated->camera_params.push_back(p);
      calibrated->trackers.push_back(std::move(tracker));
    }
    t->rig = std::move(calibrated);
    return MRT_SUCCESS;
  });
}

mrt_status mrt_track_cameras(mrt_tracker *t, const uint8_t *const frames[], const size_t strides[],
                             const size_t sizes[], size_t frame_count, mrt_pose *poses, size_t capacity,
                             size_t *count, mrt_frame_info *info) {
  return mrt::guard("mrt_track_cameras", [&] {
    const auto start = Clock::now();
    // Messages are built only on the way out of a failed call.
    auto failed = [](mrt_status status, const std::string &why) {
      return mrt::fail(status, "mrt_track_cameras: " + why);
    };
    if (!count) return failed(MRT_INVALID_VALUE, "count is NULL");
    *count = 0;
    if (!poses && capacity > 0) return failed(MRT_INVALID_VALUE, "poses is NULL but capacity > 0");
    if (!t) return failed(MRT_INVALID_VALUE, "tracker is NULL");
    if (!t->rig) return failed(MRT_INVALID_VALUE, "the tracker has no rig calibration (mrt_tracker_set_calibration)");
    mrt::CalibratedRig &rig = *t->rig;
    const size_t n_cameras = rig.cameras.size();
    if (frame_count != n_cameras)
      return failed(MRT_INVALID_VALUE, "frame_count is " + std::to_string(frame_count) + " but the rig has " +
                                           std::to_string(n_cameras) + " cameras");
    if (!frames) return failed(MRT_INVALID_VALUE, "frames is NULL");
    if (!sizes) return failed(MRT_INVALID_VALUE, "sizes is NULL");
    auto frame_name = [&](size_t i) {
      return "frames[" + std::to_string(i) + "] (camera " + std::to_string(rig.cameras[i].id) + ")";
    };
    // Every frame checked before any is tracked.
    for (size_t i = 0; i < n_cameras; ++i) {
      const auto &cam = rig.cameras[i];
      if (!frames[i]) return failed(MRT_INVALID_VALUE, frame_name(i) + " is NULL");
      const size_t stride = strides ? strides[i] : size_t(cam.width);
      if (stride < size_t(cam.width))
        return failed(MRT_INVALID_DIMENSIONS, "strides[" + std::to_string(i) + "] is " + std::to_string(stride) +
                                                  ", below camera " + std::to_string(cam.id) + "'s image_width " +
                                                  std::to_string(cam.width));
      // Past an int the trackers' stride cannot hold it (and the size below could wrap).
      if (stride > size_t(INT_MAX))
        return failed(MRT_INVALID_DIMENSIONS,
                      "strides[" + std::to_string(i) + "] is " + std::to_string(stride) + ", too large");
      const size_t need = stride * size_t(cam.height - 1) + size_t(cam.width);
      if (sizes[i] < need)
        return failed(MRT_INVALID_BUFFER_SIZE, "sizes[" + std::to_string(i) + "] is " + std::to_string(sizes[i]) +
                                                   " bytes, but " + frame_name(i) + " is " + std::to_string(cam.width) +
                                                   " x " + std::to_string(cam.height) +
                                                   " (its calibration's image size) with stride " +
                                                   std::to_string(stride) + ": needs " + std::to_string(need));
    }
    // Each camera's own view, through its own tracker: all submitted, then collected in turn.
    std::vector<mrt::CameraFrameResult> &seen = rig.results;
    seen.resize(n_cameras);
    for (size_t i = 0; i < n_cameras; ++i) {
      const int stride = strides ? int(strides[i]) : rig.cameras[i].width;
      mrt_params &p = rig.camera_params[i];
      if (mrt::effective_stride(p) != stride) {
        p.stride = stride;
        mrt_status s = make_camera_tracker(*t, p, rig.trackers[i]);
        if (s != MRT_SUCCESS) return failed(s, "camera " + std::to_string(i) + ": " + mrt_last_error());
      }
      // Sized once: the most a tracker reports (and kept at that size).
      mrt::CameraFrameResult &c = seen[i];
      c.poses.resize(size_t(p.max_robots));
      c.info = mrt_frame_info{};
      c.count = 0;
      c.status = MRT_SUCCESS;
      c.error.clear();
    }
    track_cameras_pipelined(rig.trackers, frames, sizes, seen);
    // A frame left in a camera's pipeline would be the next call's: that
    // camera's tracker starts afresh (never seen: every collect takes its
    // frame whole).
    for (size_t i = 0; i < n_cameras; ++i)
      if (!rig.trackers[i]->in_flight.empty()) {
        const mrt_status s = make_camera_tracker(*t, rig.camera_params[i], rig.trackers[i]);
        if (s != MRT_SUCCESS) return failed(s, "camera " + std::to_string(i) + ": " + mrt_last_error());
      }
    mrt_timings sum{};
    t->rejections.clear();
    for (size_t i = 0; i < n_cameras; ++i) {
      mrt::CameraFrameResult &c = seen[i];
      if (c.status != MRT_SUCCESS && c.status != MRT_CAPACITY_TOO_SMALL)
        return failed(c.status, "camera " + std::to_string(i) + ": " + c.error);
      c.count = std::min(c.count, c.poses.size());
      mrt_timings ct{};
      if (mrt_tracker_timings(rig.trackers[i].get(), &ct) == MRT_SUCCESS) {
        double *dst = &sum.upload_ms;
        const double *src = &ct.upload_ms;
        for (size_t k = 0; k < sizeof(mrt_timings) / sizeof(double); ++k) dst[k] += src[k];
      }
      const std::vector<mrt_rejection> &rejected = rig.trackers[i]->rejections;
      t->rejections.insert(t->rejections.end(), rejected.begin(), rejected.end());
    }
    // Every ring on the field, then the robots of overlaps merged.
    std::vector<mrt::field::Sighting> &sightings = rig.sightings;
    std::vector<mrt::SightingSource> &sources = rig.sighting_sources;
    std::vector<mrt_pose> &found = rig.found;
    sightings.clear();
    sources.clear();
    found.clear();
    for (size_t i = 0; i < n_cameras; ++i) {
      const auto &cam = rig.cameras[i];
      for (size_t k = 0; k < seen[i].count; ++k) {
        mrt_pose &pose = seen[i].poses[k];
        pose.camera = cam.id;
        pose.camera_mask = 1u << i;
        const mrt::field::FieldPose f = cam.map({pose.x, pose.y}, pose.heading, pose.radius, rig.config);
        if (!f.valid) {  // a ray that misses the plane: reported, without a field pose
          found.push_back(pose);
          continue;
        }
        const double border = cam.border_distance({pose.x, pose.y});
        sightings.push_back({int(i), f.x, f.y, f.heading, pose.id, pose.confidence,
                             mrt::field::sighting_weight(border, pose.radius, pose.confidence, rig.config)});
        sources.push_back({i, k});
      }
    }
    const std::vector<mrt::field::FusedRobot> robots =
        mrt::field::fuse_sightings(sightings, rig.marker_radius_mm, rig.config);
    for (const auto &r : robots) {
      const mrt::SightingSource &b = sources[r.best], &id_from = sources[r.id_source];
      mrt_pose pose = seen[b.camera].poses[b.pose];
      const mrt_pose &with_id = seen[id_from.camera].poses[id_from.pose];
      pose.id = with_id.id;
      pose.color = with_id.color;
      pose.confidence = std::max(pose.confidence, with_id.confidence);
      pose.field_x = float(r.x);
      pose.field_y = float(r.y);
      pose.field_heading = wrapped(r.heading);
      pose.camera_mask = r.camera_mask;
      found.push_back(pose);
    }
    const size_t merged = sightings.size() - robots.size();
    const uint32_t cross_camera_conflicts = t->params.unique_ids ? clear_ids_held_twice(found) : 0;

    uint32_t flags = 0;
    for (const auto &c : seen) flags |= c.info.flags;
    auto more_confident = [](const mrt_pose &a, const mrt_pose &b) { return a.confidence > b.confidence; };
    if (found.size() > size_t(t->params.max_robots)) {
      std::stable_sort(found.begin(), found.end(), more_confident);
      found.resize(size_t(t->params.max_robots));
      flags |= MRT_FLAG_ROBOTS_TRUNCATED;
    }
    const size_t n = found.size();
    if (capacity < n) std::stable_sort(found.begin(), found.end(), more_confident);
    const size_t filled = std::min(capacity, n);
    std::sort(found.begin(), found.begin() + filled, [](const mrt_pose &a, const mrt_pose &b) {
      return a.id != b.id ? a.id < b.id : a.field_x < b.field_x;
    });
    const size_t pose_size = t->params.pose_size;  // the caller's sizeof(mrt_pose)
    for (size_t i = 0; i < filled; ++i)
      mrt::write_prefix(reinterpret_cast<char *>(poses) + i * pose_size, found[i], pose_size);
    *count = n;
    if (info) {
      mrt_frame_info out{};
      out.flags = flags;
      out.robots = uint32_t(n);
      out.overlap_merged = uint32_t(merged);
      out.white_balance_gains[0] = out.white_balance_gains[1] = out.white_balance_gains[2] = 1;
      double furthest = 0;
      for (const auto &c : seen) {
        out.candidates += c.info.candidates;
        out.clusters += c.info.clusters;
        for (int r = 0; r < MRT_REJECT_REASONS; ++r) out.rejected[r] += c.info.rejected[r];
        out.id_conflicts += c.info.id_conflicts;
        out.ids_by_elimination += c.info.ids_by_elimination;
        out.radius_px += c.info.radius_px / float(n_cameras);
        out.white_balanced_regions += c.info.white_balanced_regions;
        for (int k = 0; k < 3; ++k) {
          const double off = std::abs(std::log(double(c.info.white_balance_gains[k])));
          if (off > furthest) {
            furthest = off;
            std::copy(c.info.white_balance_gains, c.info.white_balance_gains + 3, out.white_balance_gains);
          }
        }
      }
      out.id_conflicts += cross_camera_conflicts;
      std::vector<float> radii;
      for (const auto &f : found) {
        out.unknown_ids += f.id == MRT_ID_UNKNOWN;
        out.unknown_headings += std::isnan(f.heading);
        radii.push_back(f.radius);
      }
      if (!radii.empty()) {
        std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
        out.radius_median_px = radii[radii.size() / 2];
      }
      mrt::write_prefix(info, out, t->params.frame_info_size);
    }
    sum.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    t->timings = sum;
    t->has_timings = true;
    if (capacity < n)
      return failed(MRT_CAPACITY_TOO_SMALL, "pose array holds " + std::to_string(capacity) + " but " +
                                                std::to_string(n) + " robots were found");
    return MRT_SUCCESS;
  });
}

}  // extern "C"
