// What a tracker given a rig calibration holds (mrt_tracker_set_calibration):
// each camera's field model and its own tracker, which detects and decodes
// that camera's frames as its own view.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "field/field_camera.hpp"
#include "field/field_config.hpp"
#include "mrt/mrt.h"

namespace mrt {

struct TrackerDeleter {
  void operator()(mrt_tracker *t) const { mrt_tracker_destroy(t); }
};
using TrackerPtr = std::unique_ptr<mrt_tracker, TrackerDeleter>;

struct CalibratedRig {
  double marker_radius_mm = 0;
  field::FieldConfig config;
  std::vector<field::FieldCamera> cameras;
  // Per camera: its tracker's params (its image size and predicted ring
  // radius) and the tracker, made again when a frame's stride changes.
  std::vector<mrt_params> camera_params;
  std::vector<TrackerPtr> trackers;
};

// The caller's rig read and checked: MRT_SUCCESS with `out` filled (no
// trackers yet), or the status and a message naming the bad field.
mrt_status read_rig_calibration(const mrt_rig_calibration &rig, CalibratedRig &out, std::string &message);

}  // namespace mrt
