// The rig file's calibration as the C API takes it (mrt_rig_calibration and
// one mrt_camera_calibration per camera, mrt_tracker_set_calibration): the
// numbers copied as they are, the library checks them.
#pragma once

#include <vector>

#include "mrt/mrt.h"
#include "rig_file.hpp"

namespace mrt::tools {

struct RigForApi {
  std::vector<mrt_camera_calibration> cameras;
  mrt_rig_calibration rig{};  // rig.cameras points into `cameras`: do not copy a RigForApi
  RigForApi() = default;
  RigForApi(const RigForApi&) = delete;
  RigForApi& operator=(const RigForApi&) = delete;
};

// Fills `out` from a rig read by read_rig_file.
void rig_for_api(const RigCalibration& rig, RigForApi& out);

}  // namespace mrt::tools
