#include "rig_set_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/pgm_io.hpp"
#include "common/truth_json.hpp"
#include "pixel_rays.hpp"
#include "rig_scene.hpp"

namespace mrt::render {
namespace {

namespace fs = std::filesystem;

std::string frame_name(long f) {
  char name[32];
  std::snprintf(name, sizeof name, "%06ld", f);
  return name;
}

void make_folder(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw std::runtime_error(p.string() + ": cannot create folder: " + ec.message());
}

void write_text(const fs::path& p, const std::string& text) {
  std::string err;
  if (!mrt::tools::write_file_atomically(p.string(), [&](std::ostream& o) { return bool(o << text); }, err))
    throw std::runtime_error(err);
}

void write_frame(const fs::path& p, const RenderedFrame& f) {
  std::string err;
  if (!mrt::tools::write_pgm(p.string(), f.mosaic.data(), f.width, f.height, static_cast<size_t>(f.width), err))
    throw std::runtime_error(err);
}

std::string json_vec(const cv::Vec3d& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v[0], v[1], v[2]);
  return buf;
}

}  // namespace

std::string write_rig_set(const RigSetSpec& spec, const std::string& dir) {
  // Everything checked before any file is written or any camera traced.
  if (spec.frames < 1 || spec.frames > 100000) throw std::invalid_argument("rig set: frames must be 1..100000");
  if (spec.robots < 0 || spec.robots > 128) throw std::invalid_argument("rig scene: robots must be 0..128");
  if (spec.board_poses < 0 || spec.board_poses > 1000) throw std::invalid_argument("chessboard: poses must be 1..1000");
  const mrt::tools::RigCalibration rig = spec.calibration ? *spec.calibration : make_rig(spec.rig);
  const std::string problem = mrt::tools::rig_problem(rig);
  if (!problem.empty()) throw std::invalid_argument("rig: " + problem);
  // The first scene made up front: robots that do not fit are refused here.
  (void)random_field_scene(spec.rig.field_x_mm, spec.rig.field_y_mm, rig.marker_radius_mm, rig.marker_height_mm,
                           spec.robots, spec.seed * 1000003ull);
  const fs::path root(dir);
  std::string err;
  if (!mrt::tools::write_rig_file((root / "rig.yaml").string(), rig, err)) throw std::runtime_error(err);
  make_folder(root / "truth");
  std::vector<PixelRays> rays;
  for (const auto& cam : rig.cameras) {
    rays.emplace_back(cam);
    make_folder(root / ("cam" + std::to_string(cam.id)));
  }
  long seen = 0, in_two = 0, in_none = 0;
  std::map<int, long> per_camera;
  for (long f = 0; f < spec.frames; ++f) {
    const uint64_t frame_seed = spec.seed * 1000003ull + static_cast<uint64_t>(f);
    const FieldScene scene = random_field_scene(spec.rig.field_x_mm, spec.rig.field_y_mm, rig.marker_radius_mm,
                                                rig.marker_height_mm, spec.robots, frame_seed);
    const std::string name = frame_name(f);
    const FieldFloor floor(scene);
    write_text(root / "truth" / (name + ".json"), field_truth_json(scene, spec.sensor.bayer));
    std::map<int, int> cameras_of;  // robot (id with colour) -> cameras showing it whole
    for (size_t k = 0; k < rig.cameras.size(); ++k) {
      const auto& cam = rig.cameras[k];
      SensorSpec sensor = spec.sensor;
      sensor.noise_seed = frame_seed * 131 + k;
      const fs::path folder = root / ("cam" + std::to_string(cam.id));
      write_frame(folder / (name + ".pgm"), render_rig_camera(scene, floor, cam, rays[k], sensor));
      const mrt::tools::Truth truth = camera_truth(scene, cam, spec.sensor.bayer);
      if (!mrt::tools::write_truth((folder / (name + ".json")).string(), truth, err)) throw std::runtime_error(err);
      for (const auto& r : truth.robots) ++cameras_of[r.id];
      per_camera[cam.id] += static_cast<long>(truth.robots.size());
    }
    for (const FieldRobot& r : scene.robots) {
      const int n = cameras_of[r.id + (r.color == MRT_COLOR_BLUE ? 64 : 0)];
      seen += n > 0;
      in_two += n > 1;
      in_none += n == 0;
    }
  }
  if (spec.board_poses > 0) {
    for (size_t k = 0; k < rig.cameras.size(); ++k) {
      const auto& cam = rig.cameras[k];
      const fs::path folder = root / "chessboard" / ("cam" + std::to_string(cam.id));
      make_folder(folder);
      const std::vector<BoardPose> poses = chessboard_poses(cam, spec.board, spec.board_poses, spec.seed * 7919 + k);
      std::string json = "{\"board\": {\"cols\": " + std::to_string(spec.board.cols) +
                         ", \"rows\": " + std::to_string(spec.board.rows) +
                         ", \"square_mm\": " + std::to_string(spec.board.square_mm) + "},\n \"images\": [";
      for (size_t n = 0; n < poses.size(); ++n) {
        SensorSpec sensor = spec.sensor;
        sensor.noise_seed = spec.seed * 104729 + k * 1000 + n;
        const std::string name = frame_name(static_cast<long>(n));
        write_frame(folder / (name + ".pgm"), render_chessboard(cam, rays[k], spec.board, poses[n], sensor));
        json += std::string(n ? ",\n  " : "\n  ") + "{\"file\": \"" + name + ".pgm\", \"rvec\": " +
                json_vec(poses[n].rvec) + ", \"tvec\": " + json_vec(poses[n].tvec) + "}";
      }
      write_text(folder / "poses.json", json + "]}\n");
    }
  }
  std::string summary = std::to_string(rig.cameras.size()) + " cameras, " + std::to_string(spec.frames) +
                        " frames of " + std::to_string(spec.robots) + " robots: wholly in a camera's image " +
                        std::to_string(seen) + ", in two or more (overlaps) " + std::to_string(in_two) +
                        ", in none " + std::to_string(in_none) + "; per camera";
  for (const auto& [id, n] : per_camera) summary += " " + std::to_string(id) + ":" + std::to_string(n);
  return summary;
}

}  // namespace mrt::render
