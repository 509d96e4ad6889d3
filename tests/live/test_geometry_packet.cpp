// SSL-Vision geometry packets from a rig file (tools/publish/geometry_packet):
// decoded by protoc, independently of the protobuf-c code that wrote them,
// and checked against the rig's own calibration of shared/testdata/rig4.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "camera_geometry.hpp"
#include "geometry_packet.hpp"
#include "live_test_util.hpp"
#include "rig_file.hpp"
#include "ssl_text.hpp"

using namespace live_test;

namespace {

mrt::tools::RigCalibration rig4() {
  mrt::tools::RigCalibration rig;
  std::string error;
  const std::string path = env_or_die("MRT_TESTDATA") + "/rig4/rig.yaml";
  INFO(error);
  REQUIRE(mrt::tools::read_rig_file(path, rig, error));
  return rig;
}

// protoc's text of each "calib { ... }" block as key -> value, in order.
std::vector<std::map<std::string, double>> calib_blocks(const std::string& text) {
  std::vector<std::map<std::string, double>> out;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  const std::regex field(R"(^\s*(\w+): (-?[0-9.e+-]+)\s*$)");
  while (std::getline(in, line)) {
    if (line.find("calib {") != std::string::npos) {
      inside = true;
      out.emplace_back();
    } else if (inside && line.find('}') != std::string::npos) {
      inside = false;
    } else if (inside) {
      std::smatch m;
      if (std::regex_match(line, m, field)) out.back()[m[1]] = std::stod(m[2]);
    }
  }
  return out;
}

double field_int(const std::string& text, const std::string& key) {
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("\\b" + key + R"(: (-?[0-9.e+-]+))")));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("a rig's geometry packet holds each camera as SSL-Vision's OpenCV model sends it",
          "[publish][geometry]") {
  const auto rig = rig4();
  const auto field = mrt::publish::field_size_seen(rig);
  // rig4's cameras see its 6 m x 6 m field and some floor beyond it.
  CHECK(field.length_mm >= 6000);
  CHECK(field.length_mm <= 9000);
  CHECK(field.width_mm >= 6000);
  CHECK(field.width_mm <= 9000);

  TempDir tmp;
  const std::string text =
      decode_wrapper_text_with_protoc(mrt::publish::encode_geometry_packet(rig, field), tmp / "geometry.bin");
  CHECK(text.find("detection") == std::string::npos);
  CHECK(field_int(text, "field_length") == field.length_mm);
  CHECK(field_int(text, "field_width") == field.width_mm);
  CHECK(field_int(text, "max_robot_radius") == Approx(50.0));

  const auto blocks = calib_blocks(text);
  REQUIRE(blocks.size() == rig.cameras.size());
  for (size_t i = 0; i < blocks.size(); ++i) {
    INFO("camera " << i);
    const auto& b = blocks[i];
    const auto& cam = rig.cameras[i];
    CHECK(b.at("camera_id") == cam.id);
    CHECK(b.at("focal_length") == Approx((cam.camera_matrix[0] + cam.camera_matrix[4]) / 2).epsilon(1e-6));
    CHECK(b.at("principal_point_x") == Approx(cam.camera_matrix[2]).epsilon(1e-6));
    CHECK(b.at("principal_point_y") == Approx(cam.camera_matrix[5]).epsilon(1e-6));
    CHECK(b.at("distortion") == Approx(cam.distortion[0]).epsilon(1e-6));
    CHECK(b.at("pixel_image_width") == cam.image_width);
    CHECK(b.at("pixel_image_height") == cam.image_height);
    CHECK(b.at("tx") == Approx(cam.tvec[0]).epsilon(1e-6));
    CHECK(b.at("tz") == Approx(cam.tvec[2]).epsilon(1e-6));

    // The quaternion (q0..q2 the vector part, q3 the scalar) rotates field
    // vectors as R(rvec) does: q v q* against cv::Rodrigues' matrix.
    const double qx = b.at("q0"), qy = b.at("q1"), qz = b.at("q2"), qw = b.at("q3");
    CHECK(qx * qx + qy * qy + qz * qz + qw * qw == Approx(1.0).epsilon(1e-6));
    const cv::Matx33d rm = mrt::tools::rotation_of(cam);
    const double r[9] = {rm(0, 0), rm(0, 1), rm(0, 2), rm(1, 0), rm(1, 1), rm(1, 2), rm(2, 0), rm(2, 1), rm(2, 2)};
    const double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0.3, -0.5, 0.8}};
    for (const auto& p : v) {
      // t = 2 q_vec x p; p' = p + w t + q_vec x t
      const double tx = 2 * (qy * p[2] - qz * p[1]), ty = 2 * (qz * p[0] - qx * p[2]),
                   tz = 2 * (qx * p[1] - qy * p[0]);
      const double rx = p[0] + qw * tx + (qy * tz - qz * ty);
      const double ry = p[1] + qw * ty + (qz * tx - qx * tz);
      const double rz = p[2] + qw * tz + (qx * ty - qy * tx);
      CHECK(rx == Approx(r[0] * p[0] + r[1] * p[1] + r[2] * p[2]).margin(1e-6));
      CHECK(ry == Approx(r[3] * p[0] + r[4] * p[1] + r[5] * p[2]).margin(1e-6));
      CHECK(rz == Approx(r[6] * p[0] + r[7] * p[1] + r[8] * p[2]).margin(1e-6));
    }
    // The camera's centre on the field: above it, about 3.2 to 3.5 m up,
    // and it maps back to the camera frame's origin.
    const double wx = b.at("derived_camera_world_tx"), wy = b.at("derived_camera_world_ty"),
                 wz = b.at("derived_camera_world_tz");
    CHECK(wz > 3000);
    CHECK(wz < 3600);
    CHECK(r[0] * wx + r[1] * wy + r[2] * wz + cam.tvec[0] == Approx(0).margin(0.05));
    CHECK(r[6] * wx + r[7] * wy + r[8] * wz + cam.tvec[2] == Approx(0).margin(0.05));
  }
}

TEST_CASE("field sizes parse as LENGTHxWIDTH in mm", "[publish][geometry]") {
  mrt::publish::FieldSize f;
  std::string error;
  CHECK(mrt::publish::parse_field_size("9000x6000", f, error));
  CHECK(f.length_mm == 9000);
  CHECK(f.width_mm == 6000);
  for (const char* bad : {"", "9000", "9000x", "x6000", "0x6000", "9000x-1", "9e3x6000", "200000x10"}) {
    INFO(bad);
    CHECK_FALSE(mrt::publish::parse_field_size(bad, f, error));
    CHECK(error.find("LENGTHxWIDTH") != std::string::npos);
  }
}
