// The rig calibration file of a calibrated camera rig (docs/calibration.md,
// issue 12): YAML as OpenCV's cv::FileStorage writes and reads it, with the
// marker plane's height and radius and, per camera, its intrinsics, OpenCV
// distortion and field -> camera pose. Read by the tools that map poses to
// the field (mrt-replay, mrt-live) and written by mrt-calibrate and mrt-render.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace mrt::tools {

// One camera's calibration, in OpenCV's conventions: a field point X (mm,
// shared/MARKER.md's field frame: origin at the arena centre, z up) is at
// x_cam = R(rvec) X + tvec in the camera frame, then projected through the
// distortion model and camera_matrix to pixels.
struct CameraCalibration {
  int id = 0;  // the camera's number: SSL-Vision's camera_id, "camera" in poses
  int image_width = 0, image_height = 0;
  // Row-major 3 x 3: fx 0 cx / 0 fy cy / 0 0 1 (a skew term is allowed).
  std::array<double, 9> camera_matrix{};
  // OpenCV's order: k1 k2 p1 p2 [k3 [k4 k5 k6]]: 4, 5 or 8 terms.
  std::vector<double> distortion;
  std::array<double, 3> rvec{};  // Rodrigues vector, field -> camera
  std::array<double, 3> tvec{};  // mm, field -> camera
};

struct RigCalibration {
  double marker_height_mm = 0;  // the markers' plane above the floor
  double marker_radius_mm = 0;  // the marker's outer ring radius
  std::vector<CameraCalibration> cameras;  // 1..kMaxRigCameras, ids unique
};

inline constexpr int kMaxRigCameras = 16;

// Reads and checks a rig file. False with `error` naming the file and the
// field (e.g. "rig.yaml: cameras[2].camera_matrix: fx must be > 0") for a
// missing or unreadable file, a missing or malformed field, or values no
// camera has.
bool read_rig_file(const std::string& path, RigCalibration& out, std::string& error);
// As read_rig_file, from the file's text (for tests and fuzzing).
bool parse_rig_text(const std::string& text, RigCalibration& out, std::string& error);

// Checks what read_rig_file checks; "" when the rig is valid, else what is
// wrong with which field.
std::string rig_problem(const RigCalibration& rig);

// Writes the rig file (atomically: complete or absent), in the layout
// cv::FileStorage reads back with every double exact. False with `error`
// for an invalid rig (rig_problem) or a write failure.
bool write_rig_file(const std::string& path, const RigCalibration& rig, std::string& error);

}  // namespace mrt::tools
