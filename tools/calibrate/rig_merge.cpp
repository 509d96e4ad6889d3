#include "rig_merge.hpp"

#include <algorithm>

namespace mrt::calibrate {

mrt::tools::CameraCalibration* find_camera(mrt::tools::RigCalibration& rig, int id) {
  for (auto& cam : rig.cameras)
    if (cam.id == id) return &cam;
  return nullptr;
}

void merge_intrinsics(mrt::tools::RigCalibration& rig, int id, cv::Size size, const cv::Matx33d& k,
                      const std::vector<double>& distortion) {
  mrt::tools::CameraCalibration* cam = find_camera(rig, id);
  if (!cam) {
    mrt::tools::CameraCalibration added;
    added.id = id;
    rig.cameras.push_back(added);
    std::sort(rig.cameras.begin(), rig.cameras.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    cam = find_camera(rig, id);
  }
  cam->image_width = size.width;
  cam->image_height = size.height;
  for (int i = 0; i < 9; ++i) cam->camera_matrix[i] = k.val[i];
  cam->distortion = distortion;
}

bool merge_extrinsics(mrt::tools::RigCalibration& rig, int id, const cv::Vec3d& rvec, const cv::Vec3d& tvec,
                      std::string& error) {
  mrt::tools::CameraCalibration* cam = find_camera(rig, id);
  if (!cam) {
    error = "camera " + std::to_string(id) + " is not in the rig (run intrinsics for it first)";
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    cam->rvec[i] = rvec[i];
    cam->tvec[i] = tvec[i];
  }
  return true;
}

}  // namespace mrt::calibrate
