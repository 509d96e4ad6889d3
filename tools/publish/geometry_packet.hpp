// SSL-Vision geometry packets (SSL_WrapperPacket.geometry) from a rig
// calibration file: the field's size and one SSL_GeometryCameraCalibration
// per camera, filled as SSL-Vision fills them from an OpenCV calibration, so
// that SSL software which draws or re-projects with SSL-Vision's camera
// model gets mrt's cameras (issue 12).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rig_file.hpp"

namespace mrt::publish {

// The field a team's software draws, mm. Only the two sizes are required by
// SSL-Vision's format; a lab arena has no goals, so those stay 0 unless set.
struct FieldSize {
  int length_mm = 0;  // along field x, between the goal lines
  int width_mm = 0;   // along field y
  int goal_width_mm = 0, goal_depth_mm = 0;
  int boundary_width_mm = 0;
};

// "LENGTHxWIDTH" in mm (e.g. 6000x6000), each 1..100000.
bool parse_field_size(const std::string& text, FieldSize& out, std::string& error);

// The field the rig's cameras see: the box, centred on the field origin, of
// the points where the middles of each camera's image edges meet the floor,
// rounded up to 100 mm.
FieldSize field_size_seen(const tools::RigCalibration& rig);

// One camera as SSL-Vision's OpenCV path writes it
// (CameraParameters::toProtoBuffer with use_opencv_model).
struct SslCamera {
  uint32_t camera_id = 0;
  float focal_length = 0, principal_point_x = 0, principal_point_y = 0, distortion = 0;
  std::array<float, 4> q{};      // q0..q3: x, y, z, w of the field -> camera rotation
  std::array<float, 3> t{};      // tx..tz: tvec, mm
  std::array<float, 3> world{};  // derived_camera_world_tx..tz: the camera's centre, mm
  uint32_t image_width = 0, image_height = 0;
};
SslCamera ssl_camera(const tools::CameraCalibration& cam);

// The serialised SSL_WrapperPacket holding only `geometry`.
std::vector<uint8_t> encode_geometry_packet(const tools::RigCalibration& rig, const FieldSize& field);

}  // namespace mrt::publish
