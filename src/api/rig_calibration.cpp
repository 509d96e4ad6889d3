// mrt_rig_calibration read and checked field by field (the rig file's
// checks of tools/common/rig_file.cpp, for numbers that come from anywhere).
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "api/calibrated_rig.hpp"
#include "api/struct_size.hpp"

namespace mrt {

namespace {

bool finite_all(const double *v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// "" or what is wrong with camera c (its fields named without the prefix).
std::string camera_problem(const mrt_camera_calibration &c) {
  if (c.id < 0) return "id is " + std::to_string(c.id) + ", must be >= 0";
  if (c.image_width <= 0 || c.image_width % 2)
    return "image_width is " + std::to_string(c.image_width) + ", must be even and > 0";
  if (c.image_height <= 0 || c.image_height % 2)
    return "image_height is " + std::to_string(c.image_height) + ", must be even and > 0";
  const double *k = c.camera_matrix;
  if (!finite_all(k, 9)) return "camera_matrix: an element is not finite";
  if (!(k[0] > 0)) return "camera_matrix: fx is " + num(k[0]) + ", must be > 0";
  if (!(k[4] > 0)) return "camera_matrix: fy is " + num(k[4]) + ", must be > 0";
  if (k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
    return "camera_matrix: must be fx skew cx / 0 fy cy / 0 0 1 (row-major)";
  if (c.distortion_count != 4 && c.distortion_count != 5 && c.distortion_count != 8)
    return "distortion_count is " + std::to_string(c.distortion_count) + ", must be 4, 5 or 8";
  if (!finite_all(c.distortion, c.distortion_count)) return "distortion: a coefficient is not finite";
  if (!finite_all(c.rvec, 3)) return "rvec: an element is not finite";
  if (!finite_all(c.tvec, 3)) return "tvec: an element is not finite";
  return {};
}

field::FieldCamera field_camera(const mrt_camera_calibration &c, double marker_height_mm, double marker_radius_mm) {
  field::FieldCamera f;
  f.id = c.id;
  f.width = c.image_width;
  f.height = c.image_height;
  const double *k = c.camera_matrix;
  f.lens.fx = k[0];
  f.lens.cx = k[2];
  f.lens.fy = k[4];
  f.lens.cy = k[5];
  double d[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < c.distortion_count; ++i) d[i] = c.distortion[i];
  f.lens.k1 = d[0];
  f.lens.k2 = d[1];
  f.lens.p1 = d[2];
  f.lens.p2 = d[3];
  f.lens.k3 = d[4];
  f.lens.k4 = d[5];
  f.lens.k5 = d[6];
  f.lens.k6 = d[7];
  f.placement = field::CameraPlacement::from_rvec_tvec({c.rvec[0], c.rvec[1], c.rvec[2]},
                                                       {c.tvec[0], c.tvec[1], c.tvec[2]});
  f.marker_plane_z = marker_height_mm;
  f.marker_radius_mm = marker_radius_mm;
  return f;
}

}  // namespace

mrt_status read_rig_calibration(const mrt_rig_calibration &rig, CalibratedRig &out, std::string &message) {
  std::string why = struct_size_problem("struct_size", rig.struct_size, MRT_RIG_CALIBRATION_MIN_SIZE,
                                        sizeof(mrt_rig_calibration), "mrt_rig_calibration_init()");
  if (why.empty())
    why = struct_size_problem("camera_size", rig.camera_size, MRT_CAMERA_CALIBRATION_MIN_SIZE,
                              sizeof(mrt_camera_calibration), "mrt_rig_calibration_init()");
  if (!why.empty()) {
    message = why;
    return MRT_INVALID_PARAMETER;
  }
  if (!std::isfinite(rig.marker_height_mm) || rig.marker_height_mm < 0) {
    message = "marker_height_mm is " + num(rig.marker_height_mm) + ", must be finite and >= 0";
    return MRT_INVALID_PARAMETER;
  }
  if (!std::isfinite(rig.marker_radius_mm) || !(rig.marker_radius_mm > 0)) {
    message = "marker_radius_mm is " + num(rig.marker_radius_mm) + ", must be finite and > 0";
    return MRT_INVALID_PARAMETER;
  }
  if (rig.camera_count < 1 || rig.camera_count > MRT_MAX_CAMERAS) {
    message = "camera_count is " + std::to_string(rig.camera_count) + ", must be 1.." +
              std::to_string(MRT_MAX_CAMERAS);
    return MRT_INVALID_PARAMETER;
  }
  if (!rig.cameras) {
    message = "cameras is NULL";
    return MRT_INVALID_VALUE;
  }
  out = CalibratedRig{};
  out.marker_radius_mm = rig.marker_radius_mm;
  std::set<int> ids;
  for (size_t i = 0; i < rig.camera_count; ++i) {
    const auto &c = *reinterpret_cast<const mrt_camera_calibration *>(
        reinterpret_cast<const char *>(rig.cameras) + i * rig.camera_size);
    const std::string field = "cameras[" + std::to_string(i) + "].";
    why = camera_problem(c);
    if (why.empty() && !ids.insert(c.id).second) why = "id " + std::to_string(c.id) + " is another camera's too";
    field::FieldCamera f;
    if (why.empty()) {
      f = field_camera(c, rig.marker_height_mm, rig.marker_radius_mm);
      if (!(f.placement.centre.z > rig.marker_height_mm))
        why = "rvec, tvec: the camera is at z = " + num(f.placement.centre.z) +
              " mm, not above the markers' plane at marker_height_mm = " + num(rig.marker_height_mm);
      else if (!(f.expected_radius_px() > 0))
        why = "rvec: the optical axis does not meet the markers' plane in front of the camera";
    }
    if (!why.empty()) {
      message = field + why;
      return MRT_INVALID_PARAMETER;
    }
    out.cameras.push_back(f);
  }
  return MRT_SUCCESS;
}

}  // namespace mrt
