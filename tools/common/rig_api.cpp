#include "rig_api.hpp"

#include <algorithm>

namespace mrt::tools {

void rig_for_api(const RigCalibration& rig, RigForApi& out) {
  out.cameras.assign(rig.cameras.size(), mrt_camera_calibration{});
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const CameraCalibration& c = rig.cameras[i];
    mrt_camera_calibration& a = out.cameras[i];
    a.id = c.id;
    a.image_width = c.image_width;
    a.image_height = c.image_height;
    std::copy(c.camera_matrix.begin(), c.camera_matrix.end(), a.camera_matrix);
    a.distortion_count = int(std::min<size_t>(c.distortion.size(), 8));
    std::copy(c.distortion.begin(), c.distortion.begin() + a.distortion_count, a.distortion);
    std::copy(c.rvec.begin(), c.rvec.end(), a.rvec);
    std::copy(c.tvec.begin(), c.tvec.end(), a.tvec);
  }
  mrt_rig_calibration_init(&out.rig);
  out.rig.marker_height_mm = rig.marker_height_mm;
  out.rig.marker_radius_mm = rig.marker_radius_mm;
  out.rig.camera_count = out.cameras.size();
  out.rig.cameras = out.cameras.data();
}

}  // namespace mrt::tools
