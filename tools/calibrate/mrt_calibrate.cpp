// mrt-calibrate: a rig's cameras calibrated to the field (issue 12).
//   intrinsics  one camera from chessboard images (calibrateCamera)
//   extrinsics  its field pose from robots at known positions (found by
//               libmrt by their IDs) or from listed floor points (solvePnP)
// Both merge their result into the rig file: the camera's entry replaced,
// the others kept.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibrate_options.hpp"
#include "calibration_image.hpp"
#include "tool_exit.hpp"
#include "common/camera_geometry.hpp"
#include "common/pgm_io.hpp"
#include "common/rig_file.hpp"
#include "extrinsics_solver.hpp"
#include "intrinsics_calibration.hpp"
#include "known_points.hpp"
#include "rig_merge.hpp"
#include "robot_finder.hpp"

namespace {

namespace fs = std::filesystem;
using mrt::calibrate::kCalibrateConfig;

[[noreturn]] void die(const std::string& msg) {
  std::fprintf(stderr, "mrt-calibrate: %s\n", msg.c_str());
  std::exit(2);
}

void warn(const std::string& msg) { std::fprintf(stderr, "mrt-calibrate: warning: %s\n", msg.c_str()); }

using Options = mrt::calibrate::CalibrateOptions;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

mrt::tools::RigCalibration read_rig(const std::string& path) {
  mrt::tools::RigCalibration rig;
  std::string err;
  if (!mrt::tools::read_rig_file(path, rig, err)) die(err);
  return rig;
}

void write_rig(const Options& o, const mrt::tools::RigCalibration& rig) {
  std::string err;
  if (!mrt::tools::write_rig_file(o.out_path, rig, err)) die(err);
}

// The images named, folders expanded to their .pgm and .png files (sorted).
std::vector<std::string> image_files(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> in;
      for (const auto& e : fs::directory_iterator(a, ec))
        if (e.path().extension() == ".pgm" || e.path().extension() == ".png") in.push_back(e.path().string());
      if (in.empty()) die(a + ": no .pgm or .png images in the folder");
      std::sort(in.begin(), in.end());
      files.insert(files.end(), in.begin(), in.end());
    } else {
      files.push_back(a);
    }
  }
  return files;
}

int run_intrinsics(const Options& o) {
  mrt::tools::RigCalibration rig;
  std::error_code ec;
  if (fs::exists(o.rig_path, ec)) {
    rig = read_rig(o.rig_path);
  } else {
    if (std::isnan(o.marker_height_mm) || std::isnan(o.marker_radius_mm))
      die(o.rig_path + ": no such rig file; a new one needs --marker-height-mm and --marker-radius-mm");
    rig.marker_height_mm = o.marker_height_mm;
    rig.marker_radius_mm = o.marker_radius_mm;
  }
  if (!std::isnan(o.marker_height_mm)) rig.marker_height_mm = o.marker_height_mm;
  if (!std::isnan(o.marker_radius_mm)) rig.marker_radius_mm = o.marker_radius_mm;
  // Every image read and its size checked before any corner search: a bad
  // file is refused before minutes of work.
  const std::vector<std::string> files = image_files(o.images);
  std::vector<cv::Mat> images;
  for (const std::string& f : files) {
    cv::Mat grey;
    std::string err;
    if (!mrt::calibrate::load_grey(f, o.bayer, grey, err)) die(err);
    if (!images.empty() && grey.size() != images[0].size())
      die(f + ": " + std::to_string(grey.cols) + " x " + std::to_string(grey.rows) + " px, but " + files[0] + " is " +
          std::to_string(images[0].cols) + " x " + std::to_string(images[0].rows));
    images.push_back(grey);
  }
  const cv::Size size = images[0].size();
  std::vector<std::vector<cv::Point2f>> views;
  std::string without;  // the images where the board was not found
  int missed = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    std::vector<cv::Point2f> corners;
    if (mrt::calibrate::find_board_corners(images[i], o.board, corners)) {
      views.push_back(corners);
    } else if (++missed <= 3) {
      without += (without.empty() ? "" : ", ") + files[i];
    }
  }
  if (missed > 3) without += " and " + std::to_string(missed - 3) + " more";
  const std::string board_name = std::to_string(o.board.cols) + "x" + std::to_string(o.board.rows);
  if (static_cast<int>(views.size()) < kCalibrateConfig.min_board_views)
    die("too few chessboard views: " + std::to_string(views.size()) + " of " + std::to_string(files.size()) +
        " images show the whole " + board_name + " board (too few corners), at least " +
        std::to_string(kCalibrateConfig.min_board_views) + " needed" +
        (without.empty() ? std::string() : "; not found in " + without));
  if (missed) warn("no whole " + board_name + " board found in " + without + " (left out)");
  const mrt::calibrate::IntrinsicsResult r =
      mrt::calibrate::calibrate_intrinsics(views, o.board, size, o.fit_k3);
  const auto& k = r.camera_matrix;
  std::printf("camera %d: %zu of %zu images with the %dx%d board, reprojection RMS %.4f px\n", o.camera,
              views.size(), files.size(), o.board.cols, o.board.rows, r.rms_px);
  std::printf("camera %d: fx %.3f fy %.3f cx %.3f cy %.3f, k1 %.5f k2 %.5f p1 %.6f p2 %.6f k3 %.5f\n", o.camera,
              k(0, 0), k(1, 1), k(0, 2), k(1, 2), r.distortion[0], r.distortion[1], r.distortion[2],
              r.distortion[3], r.distortion[4]);
  if (!r.poorly_covered.empty()) {
    std::string parts;
    for (const std::string& p : r.poorly_covered) parts += (parts.empty() ? "" : ", ") + p;
    warn("the corners cover the image poorly: few or none in the " + parts +
         " (add views with the board there, or the lens model is extrapolated)");
  }
  mrt::calibrate::merge_intrinsics(rig, o.camera, size, k, r.distortion);
  write_rig(o, rig);
  return 0;
}

int run_extrinsics(const Options& o) {
  mrt::tools::RigCalibration rig = read_rig(o.rig_path);
  mrt::tools::CameraCalibration* cam = mrt::calibrate::find_camera(rig, o.camera);
  if (!cam) die("--camera: camera " + std::to_string(o.camera) + " is not in " + o.rig_path + " (run intrinsics first)");
  std::vector<mrt::calibrate::Correspondence> points;
  std::string err, what;
  if (!o.points_path.empty()) {
    std::vector<mrt::calibrate::FloorPoint> floor;
    if (!mrt::calibrate::read_floor_points(o.points_path, floor, err)) die(err);
    for (const auto& p : floor) points.push_back({p.pixel, p.field});
    what = std::to_string(points.size()) + " floor points";
  } else {
    std::vector<mrt::calibrate::KnownRobot> known;
    if (!mrt::calibrate::read_known_robots(o.robots_path, known, err)) die(err);
    mrt::tools::GrayImage frame;
    if (!mrt::tools::read_pgm(o.image_path, frame, err)) die(err);
    if (frame.width != cam->image_width || frame.height != cam->image_height)
      die(o.image_path + ": " + std::to_string(frame.width) + " x " + std::to_string(frame.height) +
          " px, but camera " + std::to_string(o.camera) + " in " + o.rig_path + " is " +
          std::to_string(cam->image_width) + " x " + std::to_string(cam->image_height));
    double height = o.camera_height_mm;
    const bool posed = cam->tvec[0] != 0 || cam->tvec[1] != 0 || cam->tvec[2] != 0;
    if (std::isnan(height)) {
      if (!posed)
        die("--camera-height-mm: needed, camera " + std::to_string(o.camera) + " has no pose in " + o.rig_path +
            " to take its height from");
      height = mrt::tools::camera_centre(*cam)[2];
    }
    const double depth = height - rig.marker_height_mm;
    if (!(depth > 0))
      die("--camera-height-mm: the camera (" + num(height) +
          " mm) must be above the marker plane (" + num(rig.marker_height_mm) + " mm)");
    mrt::calibrate::FinderSpec spec;
    spec.device = o.device;
    spec.bayer = o.bayer;
    spec.radius_px = static_cast<float>(std::sqrt(cam->camera_matrix[0] * cam->camera_matrix[4]) *
                                        rig.marker_radius_mm / depth);
    spec.radius_low = static_cast<float>(kCalibrateConfig.robot_radius_low);
    spec.radius_high = static_cast<float>(kCalibrateConfig.robot_radius_high);
    for (const auto& k : known) spec.blue_rings = spec.blue_rings || k.id >= 64;
    if (!(spec.radius_px >= MRT_RADIUS_MIN_PX && spec.radius_px <= MRT_RADIUS_MAX_PX))
      die("the expected ring radius " + num(spec.radius_px) + " px (from the intrinsics and " +
          "the camera height) is outside the tracker's range: check --camera-height-mm and the rig's marker radius");
    std::vector<mrt::calibrate::FoundRobot> found;
    if (!mrt::calibrate::find_robots(frame, spec, found, err)) die(o.image_path + ": " + err);
    // A ring cut by the image border has its centre pulled inwards: left out.
    int cut = 0;
    for (size_t i = found.size(); i-- > 0;) {
      const auto& f = found[i];
      if (f.pixel.x - f.radius < 0 || f.pixel.y - f.radius < 0 || f.pixel.x + f.radius > frame.width - 1 ||
          f.pixel.y + f.radius > frame.height - 1) {
        found.erase(found.begin() + static_cast<long>(i));
        ++cut;
      }
    }
    std::map<int, int> seen;  // id -> times found
    for (const auto& f : found)
      if (f.id >= 0) ++seen[f.id];
    int unlisted = 0;
    for (const auto& id_count : seen) {
      const int id = id_count.first;
      unlisted += std::none_of(known.begin(), known.end(), [&](const auto& k) { return k.id == id; });
    }
    int twice = 0;
    for (const auto& k : known) {
      const auto s = seen.find(k.id);
      if (s == seen.end()) continue;
      if (s->second > 1) {  // which one stands where it is said to is not known: neither is used
        ++twice;
        continue;
      }
      for (const auto& f : found)
        if (f.id == k.id) points.push_back({f.pixel, {k.x_mm, k.y_mm, rig.marker_height_mm}});
    }
    what = std::to_string(points.size()) + " of " + std::to_string(known.size()) + " listed robots found (" +
           std::to_string(found.size()) + " whole rings, " + std::to_string(cut) + " cut by the border left out, " +
           std::to_string(unlisted) + " IDs not listed" +
           (twice ? ", " + std::to_string(twice) + " IDs seen twice left out" : std::string()) + ")";
    if (static_cast<int>(points.size()) < kCalibrateConfig.min_known_points)
      die(o.robots_path + ": too few robots: " + what + ", at least " +
          std::to_string(kCalibrateConfig.min_known_points) + " needed");
  }
  if (static_cast<int>(points.size()) < kCalibrateConfig.min_known_points)
    die(o.points_path + ": too few points: " + std::to_string(points.size()) + ", at least " +
        std::to_string(kCalibrateConfig.min_known_points) + " needed");
  mrt::calibrate::ExtrinsicsResult r;
  try {
    r = mrt::calibrate::solve_extrinsics(*cam, points);
  } catch (const std::exception& e) {
    die(e.what());
  }
  if (!mrt::calibrate::merge_extrinsics(rig, o.camera, r.rvec, r.tvec, err)) die(err);
  const cv::Vec3d centre = mrt::tools::camera_centre(*cam);
  std::printf("camera %d: %s; residual %.3f px RMS (max %.3f), %.3f mm RMS (max %.3f) on the plane; "
              "camera at (%.1f, %.1f, %.1f) mm\n",
              o.camera, what.c_str(), r.rms_px, r.max_px, r.rms_mm, r.max_mm, centre[0], centre[1], centre[2]);
  write_rig(o, rig);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Options o;
    std::string error;
    const mrt::tools::ParseOutcome outcome =
        mrt::calibrate::parse_calibrate_options(std::vector<std::string>(argv + 1, argv + argc), o, error);
    if (auto status = mrt::tools::exit_before_run(outcome, "mrt-calibrate", mrt::calibrate::calibrate_help_text, error))
      return *status;
    return o.command == "intrinsics" ? run_intrinsics(o) : run_extrinsics(o);
  } catch (const std::exception& e) {
    die(e.what());
  }
}
