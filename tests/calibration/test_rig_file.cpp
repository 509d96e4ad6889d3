// The rig calibration file (tools/common/rig_file.*): the sample rig of
// shared/testdata/rig4 reads as the renderer wrote it, a written rig reads
// back with every double exact, and each malformed field is refused with a
// message naming it.
#include "rig_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using mrt::tools::CameraCalibration;
using mrt::tools::RigCalibration;

std::string testdata() {
  const char* dir = std::getenv("MRT_TESTDATA");
  return dir ? dir : "../shared/testdata";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Replaces the first occurrence of `from` in `text` (which must hold it).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("the sample rig4 rig file reads as its renderer wrote it", "[rig]") {
  RigCalibration rig;
  std::string error;
  REQUIRE(mrt::tools::read_rig_file(testdata() + "/rig4/rig.yaml", rig, error));
  CHECK(error.empty());
  CHECK(rig.marker_height_mm == 100.0);
  CHECK(rig.marker_radius_mm == 50.0);
  REQUIRE(rig.cameras.size() == 4);
  for (int k = 0; k < 4; ++k) {
    const CameraCalibration& cam = rig.cameras[k];
    CHECK(cam.id == k);
    CHECK(cam.image_width == 1024);
    CHECK(cam.image_height == 1024);
    CHECK(cam.distortion.size() == 5);
    CHECK(cam.camera_matrix[8] == 1.0);
  }
  // Exact values from the file's text (camera 0).
  CHECK(rig.cameras[0].camera_matrix[0] == 817.27070070442664);
  CHECK(rig.cameras[0].camera_matrix[2] == 509.67238648185366);
  CHECK(rig.cameras[0].distortion[0] == -0.19506967376049036);
  CHECK(rig.cameras[0].rvec[0] == 3.0897983783254883);
  CHECK(rig.cameras[0].tvec[2] == 3192.0529068263145);
}

TEST_CASE("a written rig file reads back with every value exact", "[rig]") {
  RigCalibration rig;
  rig.marker_height_mm = 87.5;
  rig.marker_radius_mm = 42.25;
  for (int k = 0; k < 3; ++k) {
    CameraCalibration cam;
    cam.id = 10 + k;
    cam.image_width = 1280 + 16 * k;
    cam.image_height = 960;
    cam.camera_matrix = {901.123456789012 + k, 0, 640.1 / 3, 0, 899.987654321 - k, 480.0 / 7, 0, 0, 1};
    cam.distortion = k == 1 ? std::vector<double>{-0.2, 0.05, 1e-4, -2e-4, 0.01, 0.3, -0.02, 0.001}
                            : std::vector<double>{-0.1 / 3, 0.02, 0, 0, 1.0 / 9};
    cam.rvec = {3.1 - k / 7.0, 0.01 * k, -0.02};
    cam.tvec = {-1500.0 / 7 + k, 1234.5678901234567, 3300.0};
    rig.cameras.push_back(cam);
  }
  const auto path = (std::filesystem::temp_directory_path() / "mrt-test-rig.yaml").string();
  std::string error;
  REQUIRE(mrt::tools::write_rig_file(path, rig, error));
  RigCalibration back;
  REQUIRE(mrt::tools::read_rig_file(path, back, error));
  std::filesystem::remove(path);
  CHECK(back.marker_height_mm == rig.marker_height_mm);
  CHECK(back.marker_radius_mm == rig.marker_radius_mm);
  REQUIRE(back.cameras.size() == rig.cameras.size());
  for (size_t k = 0; k < rig.cameras.size(); ++k) {
    CHECK(back.cameras[k].id == rig.cameras[k].id);
    CHECK(back.cameras[k].image_width == rig.cameras[k].image_width);
    CHECK(back.cameras[k].camera_matrix == rig.cameras[k].camera_matrix);
    CHECK(back.cameras[k].distortion == rig.cameras[k].distortion);
    CHECK(back.cameras[k].rvec == rig.cameras[k].rvec);
    CHECK(back.cameras[k].tvec == rig.cameras[k].tvec);
  }
}

TEST_CASE("a malformed rig file is refused with the field named", "[rig]") {
  const std::string good = slurp(testdata() + "/rig4/rig.yaml");
  RigCalibration rig;
  std::string error;
  REQUIRE(mrt::tools::parse_rig_text(good, rig, error));

  struct Case {
    const char* what;
    std::string text;
    const char* named;
  };
  const Case cases[] = {
      {"no marker height", replaced(good, "marker_height_mm: 100.", "marker_height: 100."), "marker_height_mm"},
      {"zero marker radius", replaced(good, "marker_radius_mm: 50.", "marker_radius_mm: 0."),
       "marker_radius_mm"},
      {"a text id", replaced(good, "id: 0", "id: zero"), "cameras[0].id"},
      {"duplicate ids", replaced(good, "id: 1", "id: 0"), "cameras[1].id"},
      {"no image width", replaced(good, "image_width", "width"), "cameras[0].image_width"},
      {"negative focal length", replaced(good, "817.27070070442664, 0.", "-817.27070070442664, 0."),
       "cameras[0].camera_matrix"},
      {"a 2 x 3 camera matrix", replaced(good, "rows: 3\n         cols: 3", "rows: 2\n         cols: 3"),
       "cameras[0].camera_matrix"},
      {"three distortion terms",
       replaced(good, "cols: 5\n         dt: d\n         data: [ -0.19506967376049036, 0.029999999999999999, 0., 0., 0. ]",
                "cols: 3\n         dt: d\n         data: [ -0.19506967376049036, 0.03, 0. ]"),
       "cameras[0].distortion_coefficients"},
      {"no cameras", good.substr(0, good.find("cameras:")), "cameras"},
      {"not YAML", "{{{ this is : not [ yaml", "rig"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    error.clear();
    CHECK_FALSE(mrt::tools::parse_rig_text(c.text, rig, error));
    CHECK(error.find(c.named) != std::string::npos);
    INFO(error);
  }
  CHECK_FALSE(mrt::tools::read_rig_file("/nonexistent/rig.yaml", rig, error));
  CHECK(error.find("cannot open") != std::string::npos);
}

