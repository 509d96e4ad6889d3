// The renderer's calibrated-rig scenes (issue 12): the pixel truth agrees
// with cv::projectPoints of the field truth through rig.yaml, robots in an
// overlap are in both cameras' pixel truth, and the rendered rings lie where
// the lens model puts them (the inverse rendering matches the forward model).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include "common/camera_geometry.hpp"
#include "common/pgm_io.hpp"
#include "common/rig_file.hpp"
#include "common/truth_json.hpp"
#include "rig_set_writer.hpp"

namespace {

namespace fs = std::filesystem;

struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("mrt-rig-scene-" + std::to_string(::getpid()));
  ScratchDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return nlohmann::json::parse(s.str());
}

// A small 2 x 1 rig (low resolution keeps it fast) with a wide overlap.
mrt::render::RigSetSpec small_rig() {
  mrt::render::RigSetSpec spec;
  spec.rig.cols = 2;
  spec.rig.rows = 1;
  spec.rig.width = 320;
  spec.rig.height = 320;
  spec.rig.field_x_mm = 2400;
  spec.rig.field_y_mm = 1200;
  spec.rig.overlap_mm = 500;
  spec.rig.tilt_deg = 3;
  spec.robots = 20;
  spec.seed = 12;
  spec.rig.seed = 12;
  return spec;
}

}  // namespace

TEST_CASE("rig scene: pixel truth is cv::projectPoints of the field truth, overlaps in both cameras") {
  ScratchDir dir;
  const mrt::render::RigSetSpec spec = small_rig();
  mrt::render::write_rig_set(spec, dir.path.string());
  mrt::tools::RigCalibration rig;
  std::string err;
  REQUIRE(mrt::tools::read_rig_file((dir.path / "rig.yaml").string(), rig, err));
  REQUIRE(rig.cameras.size() == 2);
  const nlohmann::json field = read_json(dir.path / "truth" / "000000.json");
  REQUIRE(field["marker_height_mm"].get<double>() == 100.0);
  REQUIRE(field["robots"].size() == 20);
  const double h = field["marker_height_mm"], radius = field["marker_radius_mm"];

  int in_both = 0;
  std::map<int, int> cameras_showing;  // robot id -> pixel truth files listing it
  for (const auto& cam : rig.cameras) {
    mrt::tools::Truth truth;
    REQUIRE(mrt::tools::read_truth((dir.path / ("cam" + std::to_string(cam.id)) / "000000.json").string(), truth, err));
    std::map<int, mrt::tools::TruthRobot> by_id;
    for (const auto& r : truth.robots) by_id[r.id] = r;
    for (const auto& r : field["robots"]) {
      const double x = r["field"]["x"], y = r["field"]["y"], heading = r["field"]["heading"];
      // Independently of the renderer: is the whole ring inside this image?
      std::vector<cv::Point3d> pts;
      for (int k = 0; k < 32; ++k)
        pts.emplace_back(x + radius * std::cos(k * M_PI / 16), y + radius * std::sin(k * M_PI / 16), h);
      pts.emplace_back(x, y, h);
      pts.emplace_back(x + 0.5 * std::cos(heading), y + 0.5 * std::sin(heading), h);
      std::vector<cv::Point2d> px;
      cv::projectPoints(pts, cv::Vec3d(cam.rvec.data()), cv::Vec3d(cam.tvec.data()),
                        mrt::tools::camera_matrix_of(cam), mrt::tools::distortion_of(cam), px);
      bool inside = true;
      for (int k = 0; k < 32; ++k)
        inside = inside && px[k].x >= 0 && px[k].y >= 0 && px[k].x <= cam.image_width - 1 &&
                 px[k].y <= cam.image_height - 1;
      const int id = r["id"];
      INFO("camera " << cam.id << " robot " << id);
      REQUIRE(by_id.count(id) == (inside ? 1u : 0u));
      if (!inside) continue;
      ++cameras_showing[id];
      const mrt::tools::TruthRobot& t = by_id[id];
      CHECK(std::hypot(t.x - px[32].x, t.y - px[32].y) < 1e-3);
      const double heading_px = std::atan2(px[33].y - px[32].y, px[33].x - px[32].x);
      CHECK(std::fabs(std::remainder(t.heading - heading_px, 2 * M_PI)) < 1e-3);
    }
  }
  for (const auto& [id, n] : cameras_showing) in_both += n == 2;
  // The 500 mm overlap of a 2400 mm field holds some of 20 robots.
  CHECK(in_both >= 2);
  CHECK(cameras_showing.size() >= 18);
}

TEST_CASE("rig scene: rings are rendered where the lens model projects them") {
  ScratchDir dir;
  mrt::render::RigSetSpec spec = small_rig();
  spec.sensor.noise_sigma = 0;
  spec.sensor.blur_sigma = 0;
  // R about 28 px: a ring band of 4.5 px, two Bayer cells wide.
  spec.rig.width = spec.rig.height = 480;
  spec.rig.field_x_mm = 1200;
  spec.rig.field_y_mm = 600;
  spec.rig.overlap_mm = 250;
  mrt::render::write_rig_set(spec, dir.path.string());
  mrt::tools::RigCalibration rig;
  std::string err;
  REQUIRE(mrt::tools::read_rig_file((dir.path / "rig.yaml").string(), rig, err));
  const nlohmann::json field = read_json(dir.path / "truth" / "000000.json");
  const double h = field["marker_height_mm"], radius = field["marker_radius_mm"];
  int checked = 0;
  for (const auto& cam : rig.cameras) {
    mrt::tools::GrayImage img;
    REQUIRE(mrt::tools::read_pgm((dir.path / ("cam" + std::to_string(cam.id)) / "000000.pgm").string(), img, err));
    for (const auto& r : field["robots"]) {
      // Mid-band ring points (0.92 R) through the true lens: the GRBG cell
      // there must be red (R high, G and B low), and a point at 1.5 R floor.
      std::vector<cv::Point3d> ring, floor;
      const double x = r["field"]["x"], y = r["field"]["y"];
      for (int k = 0; k < 16; ++k) {
        ring.emplace_back(x + 0.92 * radius * std::cos(k * M_PI / 8), y + 0.92 * radius * std::sin(k * M_PI / 8), h);
        floor.emplace_back(x + 1.5 * radius * std::cos(k * M_PI / 8), y + 1.5 * radius * std::sin(k * M_PI / 8), h);
      }
      const auto ring_px = mrt::tools::project_field_points(cam, ring);
      const auto floor_px = mrt::tools::project_field_points(cam, floor);
      bool inside = true;
      for (const auto& p : floor_px)
        inside = inside && p.x >= 2 && p.y >= 2 && p.x < cam.image_width - 2 && p.y < cam.image_height - 2;
      if (!inside) continue;
      auto at = [&](int px, int py) { return static_cast<int>(img.pixels[static_cast<size_t>(py) * img.width + px]); };
      int red = 0, not_red = 0;
      for (size_t k = 0; k < ring_px.size(); ++k) {
        // The GRBG cell whose centre is nearest: R at (odd x, even y).
        for (const auto* set : {&ring_px, &floor_px}) {
          const cv::Point2d p = (*set)[k];
          const int cx = 2 * static_cast<int>(std::lround((p.x - 0.5) / 2)), cy = 2 * static_cast<int>(std::lround((p.y - 0.5) / 2));
          const int g = at(cx, cy), rr = at(cx + 1, cy), b = at(cx, cy + 1);
          const bool is_red = rr > 150 && g < 110 && b < 110;
          if (set == &ring_px) {
            red += is_red;
            continue;
          }
          // A floor point on a neighbour's marker (centres 2.2 R apart) counts as floor.
          bool on_neighbour = false;
          for (const auto& o : field["robots"])
            on_neighbour = on_neighbour || (o["id"] != r["id"] &&
                                            std::hypot(floor[k].x - o["field"]["x"].get<double>(),
                                                       floor[k].y - o["field"]["y"].get<double>()) < 1.05 * radius);
          not_red += on_neighbour || !is_red;
        }
      }
      INFO("camera " << cam.id << " robot " << r["id"].get<int>() << ": " << red << " of 16 ring points red, "
                     << not_red << " of 16 floor points not");
      CHECK(red >= 13);
      CHECK(not_red == 16);
      ++checked;
    }
  }
  CHECK(checked >= 18);
}

TEST_CASE("rig scene: bad rig specs are refused with the field named") {
  mrt::render::RigSpec spec;
  spec.cols = 5;
  spec.rows = 4;
  CHECK_THROWS_WITH(mrt::render::make_rig(spec), Catch::Contains("cols x rows"));
  spec = {};
  spec.k1 = -0.5;
  spec.k2 = 0;
  CHECK_THROWS_WITH(mrt::render::make_rig(spec), Catch::Contains("fold"));
  spec = {};
  spec.camera_height_mm = 300;
  CHECK_THROWS_WITH(mrt::render::make_rig(spec), Catch::Contains("camera height"));
}
