#include "geometry_packet.hpp"

#include <algorithm>
#include <cmath>

#include "camera_geometry.hpp"
#include "ssl_vision.pb-c.h"
#include "strict_number.hpp"

namespace mrt::publish {
namespace {

// The unit quaternion (x, y, z, w) of a rotation matrix, by the branch that
// keeps the division well away from zero (as SSL-Vision's
// quaternionFromOpenCVCalibration does).
std::array<double, 4> quaternion_of(const cv::Matx33d& r) {
  auto at = [&](int i, int j) { return r(i, j); };
  std::array<double, 4> q{};
  const double trace = at(0, 0) + at(1, 1) + at(2, 2);
  if (trace > 0) {
    double s = std::sqrt(trace + 1.0);
    q[3] = 0.5 * s;
    s = 0.5 / s;
    q[0] = (at(2, 1) - at(1, 2)) * s;
    q[1] = (at(0, 2) - at(2, 0)) * s;
    q[2] = (at(1, 0) - at(0, 1)) * s;
  } else {
    const int i = at(0, 0) < at(1, 1) ? (at(1, 1) < at(2, 2) ? 2 : 1) : (at(0, 0) < at(2, 2) ? 2 : 0);
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    double s = std::sqrt(at(i, i) - at(j, j) - at(k, k) + 1.0);
    q[i] = 0.5 * s;
    s = 0.5 / s;
    q[3] = (at(k, j) - at(j, k)) * s;
    q[j] = (at(j, i) + at(i, j)) * s;
    q[k] = (at(k, i) + at(i, k)) * s;
  }
  return q;
}

}  // namespace

bool parse_field_size(const std::string& text, FieldSize& out, std::string& error) {
  const size_t sep = text.find('x');
  long length = 0, width = 0;
  if (sep == std::string::npos || !mrt::tools::parse_int(text.substr(0, sep), 1, 100000, length) ||
      !mrt::tools::parse_int(text.substr(sep + 1), 1, 100000, width)) {
    error = "expects LENGTHxWIDTH in mm, each 1..100000 (e.g. 6000x6000)";
    return false;
  }
  out.length_mm = static_cast<int>(length);
  out.width_mm = static_cast<int>(width);
  return true;
}

FieldSize field_size_seen(const tools::RigCalibration& rig) {
  const cv::Vec2d half = tools::field_half_extent_seen(rig);
  const double half_x = half[0], half_y = half[1];
  auto round_up = [](double half) { return static_cast<int>(std::ceil(2 * half / 100.0) * 100); };
  FieldSize f;
  f.length_mm = std::clamp(round_up(half_x), 100, 100000);
  f.width_mm = std::clamp(round_up(half_y), 100, 100000);
  return f;
}

SslCamera ssl_camera(const tools::CameraCalibration& cam) {
  SslCamera s;
  s.camera_id = static_cast<uint32_t>(cam.id);
  s.focal_length = static_cast<float>((cam.camera_matrix[0] + cam.camera_matrix[4]) / 2);
  s.principal_point_x = static_cast<float>(cam.camera_matrix[2]);
  s.principal_point_y = static_cast<float>(cam.camera_matrix[5]);
  s.distortion = static_cast<float>(cam.distortion[0]);
  const auto q = quaternion_of(tools::rotation_of(cam));
  for (int i = 0; i < 4; ++i) s.q[i] = static_cast<float>(q[i]);
  const cv::Vec3d c = tools::camera_centre(cam);
  for (int i = 0; i < 3; ++i) {
    s.t[i] = static_cast<float>(cam.tvec[i]);
    s.world[i] = static_cast<float>(c[i]);
  }
  s.image_width = static_cast<uint32_t>(cam.image_width);
  s.image_height = static_cast<uint32_t>(cam.image_height);
  return s;
}

std::vector<uint8_t> encode_geometry_packet(const tools::RigCalibration& rig, const FieldSize& field) {
  SSLGeometryFieldSize size;
  ssl__geometry_field_size__init(&size);
  size.field_length = field.length_mm;
  size.field_width = field.width_mm;
  size.goal_width = field.goal_width_mm;
  size.goal_depth = field.goal_depth_mm;
  size.boundary_width = field.boundary_width_mm;
  size.has_max_robot_radius = 1;
  // The marker is what mrt sees of a robot: its ring's radius.
  size.max_robot_radius = static_cast<float>(rig.marker_radius_mm);

  std::vector<SSLGeometryCameraCalibration> calib(rig.cameras.size());
  std::vector<SSLGeometryCameraCalibration*> calib_ptr;
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const SslCamera s = ssl_camera(rig.cameras[i]);
    SSLGeometryCameraCalibration& c = calib[i];
    ssl__geometry_camera_calibration__init(&c);
    c.camera_id = s.camera_id;
    c.focal_length = s.focal_length;
    c.principal_point_x = s.principal_point_x;
    c.principal_point_y = s.principal_point_y;
    c.distortion = s.distortion;
    c.q0 = s.q[0];
    c.q1 = s.q[1];
    c.q2 = s.q[2];
    c.q3 = s.q[3];
    c.tx = s.t[0];
    c.ty = s.t[1];
    c.tz = s.t[2];
    c.has_derived_camera_world_tx = c.has_derived_camera_world_ty = c.has_derived_camera_world_tz = 1;
    c.derived_camera_world_tx = s.world[0];
    c.derived_camera_world_ty = s.world[1];
    c.derived_camera_world_tz = s.world[2];
    c.has_pixel_image_width = c.has_pixel_image_height = 1;
    c.pixel_image_width = s.image_width;
    c.pixel_image_height = s.image_height;
    calib_ptr.push_back(&c);
  }
  SSLGeometryData data;
  ssl__geometry_data__init(&data);
  data.field = &size;
  data.n_calib = calib_ptr.size();
  data.calib = calib_ptr.data();
  SSLWrapperPacket wrapper;
  ssl__wrapper_packet__init(&wrapper);
  wrapper.geometry = &data;
  std::vector<uint8_t> bytes(ssl__wrapper_packet__get_packed_size(&wrapper));
  ssl__wrapper_packet__pack(&wrapper, bytes.data());
  return bytes;
}

}  // namespace mrt::publish
