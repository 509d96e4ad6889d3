// mrt-calibrate's edits of a rig file (issue 12): one camera's entry
// replaced, every other one kept as it was.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "common/rig_file.hpp"

namespace mrt::calibrate {

// The camera of `id`, or nullptr.
mrt::tools::CameraCalibration* find_camera(mrt::tools::RigCalibration& rig, int id);

// Camera `id`'s image size and intrinsics set; its pose kept (zero for a
// camera the rig did not have, which is added, in id order).
void merge_intrinsics(mrt::tools::RigCalibration& rig, int id, cv::Size image_size, const cv::Matx33d& camera_matrix,
                      const std::vector<double>& distortion);

// Camera `id`'s pose set; false with `error` when the rig has no such camera.
bool merge_extrinsics(mrt::tools::RigCalibration& rig, int id, const cv::Vec3d& rvec, const cv::Vec3d& tvec,
                      std::string& error);

}  // namespace mrt::calibrate
