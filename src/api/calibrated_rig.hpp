// What a tracker given a rig calibration holds (mrt_tracker_set_calibration):
// each camera's field model and its own tracker, which detects and decodes
// that camera's frames as its own view.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "field/field_camera.hpp"
#include "field/field_config.hpp"
#include "field/overlap_fusion.hpp"
#include "mrt/mrt.h"

namespace mrt {

struct TrackerDeleter {
  void operator()(mrt_tracker *t) const { mrt_tracker_destroy(t); }
};
using TrackerPtr = std::unique_ptr<mrt_tracker, TrackerDeleter>;

// One camera's part of an mrt_track_cameras call: its tracker's poses
// (the first `count` of `poses`, which holds the tracker's max_robots),
// info, and the status and message of its collect.
struct CameraFrameResult {
  std::vector<mrt_pose> poses;
  mrt_frame_info info{};
  size_t count = 0;
  mrt_status status = MRT_SUCCESS;
  std::string error;  // mrt_last_error() of the call that failed
};

// Which camera's pose (its index in that camera's results) a sighting
// came from.
struct SightingSource {
  size_t camera = 0;
  size_t pose = 0;
};

struct CalibratedRig {
  double marker_radius_mm = 0;
  field::FieldConfig config;
  std::vector<field::FieldCamera> cameras;
  // Per camera: its tracker's params (its image size and predicted ring
  // radius) and the tracker, made again when a frame's stride changes.
  std::vector<mrt_params> camera_params;
  std::vector<TrackerPtr> trackers;
  // The last call's, per camera, and its field sightings (with the pose
  // each came from) and reported poses; kept so that steady-state tracking
  // does not allocate them again.
  std::vector<CameraFrameResult> results;
  std::vector<field::Sighting> sightings;
  std::vector<SightingSource> sighting_sources;
  std::vector<mrt_pose> found;
};

// The caller's rig read and checked: MRT_SUCCESS with `out` filled (no
// trackers yet), or the status and a message naming the bad field.
mrt_status read_rig_calibration(const mrt_rig_calibration &rig, CalibratedRig &out, std::string &message);

}  // namespace mrt
