#include "rig_layout.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/calib3d.hpp>

#include "rng.hpp"

namespace mrt::render {
namespace {

constexpr double kMaxYawDeg = 2.0;      // cameras turned about their axis, as mounted by hand
constexpr double kMaxCentreOffsetPx = 8;  // principal point off the image centre

void check(const RigSpec& s) {
  auto bad = [](const std::string& why) { throw std::invalid_argument("rig: " + why); };
  if (s.cols < 1 || s.rows < 1 || s.cols * s.rows > mrt::tools::kMaxRigCameras)
    bad("cameras: cols x rows must be 1.." + std::to_string(mrt::tools::kMaxRigCameras));
  if (s.width < 16 || s.height < 16 || s.width > 16384 || s.height > 16384) bad("width/height must be 16..16384");
  if (!(s.field_x_mm >= 100 && s.field_x_mm <= 1e6 && s.field_y_mm >= 100 && s.field_y_mm <= 1e6))
    bad("field size must be 100..1e6 mm");
  if (!(s.overlap_mm >= 0 && s.overlap_mm <= 1e6)) bad("overlap must be 0..1e6 mm");
  if (!(s.tilt_deg >= 0 && s.tilt_deg <= 30)) bad("tilt must be 0..30 deg");
  if (!(s.k1 >= -0.5 && s.k1 <= 0.5 && s.k2 >= -0.5 && s.k2 <= 0.5)) bad("k1, k2 must be -0.5..0.5");
  if (!(s.marker_radius_mm > 0 && s.marker_radius_mm <= 1000)) bad("marker radius must be 0..1000 mm");
  if (!(s.marker_height_mm >= 0 && s.marker_height_mm <= 1e4)) bad("marker height must be 0..1e4 mm");
  if (!(s.camera_height_mm > s.marker_height_mm + 10 * s.marker_radius_mm && s.camera_height_mm <= 1e5))
    bad("camera height must be above the marker plane by 10 marker radii (and at most 1e5 mm)");
}

// Distorted radius of undistorted normalised radius r.
double radial(const RigSpec& s, double r) { return r * (1 + s.k1 * r * r + s.k2 * r * r * r * r); }

cv::Matx33d axis_rotation(const cv::Vec3d& axis, double angle) {
  cv::Matx33d r;
  cv::Rodrigues(axis * angle, r);
  return r;
}

}  // namespace

mrt::tools::RigCalibration make_rig(const RigSpec& s) {
  check(s);
  mrt::tools::RigCalibration rig;
  rig.marker_height_mm = s.marker_height_mm;
  rig.marker_radius_mm = s.marker_radius_mm;
  const double depth = s.camera_height_mm - s.marker_height_mm;
  const double cell_x = s.field_x_mm / s.cols, cell_y = s.field_y_mm / s.rows;
  // Focal length: the midpoint of each image edge sees half a cell plus half
  // the overlap from the axis (before tilt); the tighter of the two axes wins
  // so that both overlap at least that much.
  const double half_x = (cell_x + s.overlap_mm) / 2 / depth, half_y = (cell_y + s.overlap_mm) / 2 / depth;
  const double f = std::min(s.width / 2.0 / radial(s, half_x), s.height / 2.0 / radial(s, half_y));
  const auto folds = [] {
    return std::invalid_argument("rig: k1, k2 fold the lens over before the image edge (no focal length fits)");
  };
  if (!(f > 0) || !std::isfinite(f)) throw folds();
  // The image corner must lie where the lens still maps outwards (dr_d/dr > 0).
  const double corner = std::hypot(s.width, s.height) / 2 / f;
  for (double r = 0; radial(s, r) < corner; r += 1e-3)
    if (1 + 3 * s.k1 * r * r + 5 * s.k2 * r * r * r * r <= 0 || r > 10) throw folds();

  Rng rng = Rng::stream(s.seed, 0x816ull);
  // Looking straight down: camera x = field x, camera y = -field y, z down.
  const cv::Matx33d down(1, 0, 0, 0, -1, 0, 0, 0, -1);
  for (int k = 0; k < s.cols * s.rows; ++k) {
    const int row = k / s.cols, col = k % s.cols;
    mrt::tools::CameraCalibration cam;
    cam.id = k;
    cam.image_width = s.width;
    cam.image_height = s.height;
    const double cx = (s.width - 1) / 2.0 + rng.uniform(-kMaxCentreOffsetPx, kMaxCentreOffsetPx);
    const double cy = (s.height - 1) / 2.0 + rng.uniform(-kMaxCentreOffsetPx, kMaxCentreOffsetPx);
    cam.camera_matrix = {f, 0, cx, 0, f, cy, 0, 0, 1};
    cam.distortion = {s.k1, s.k2, 0, 0, 0};
    const double tilt = s.tilt_deg * M_PI / 180 * rng.uniform(0.5, 1.0);
    const double lean = rng.uniform(-M_PI, M_PI);
    const double yaw = kMaxYawDeg * M_PI / 180 * rng.uniform(-1.0, 1.0);
    const cv::Matx33d r = axis_rotation({0, 0, 1}, yaw) *
                          axis_rotation({std::cos(lean), std::sin(lean), 0}, tilt) * down;
    // Aim the optical axis at the cell's centre on the marker plane.
    const cv::Vec3d axis = r.t() * cv::Vec3d(0, 0, 1);  // in the field, pointing down
    const cv::Vec3d target(-s.field_x_mm / 2 + (col + 0.5) * cell_x, s.field_y_mm / 2 - (row + 0.5) * cell_y,
                           s.marker_height_mm);
    const cv::Vec3d centre = target - axis * (depth / -axis[2]);
    const cv::Vec3d t = -(r * centre);
    cv::Vec3d rvec;
    cv::Rodrigues(r, rvec);
    for (int i = 0; i < 3; ++i) {
      cam.rvec[i] = rvec[i];
      cam.tvec[i] = t[i];
    }
    rig.cameras.push_back(cam);
  }
  return rig;
}

}  // namespace mrt::render
