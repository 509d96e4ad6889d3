// A camera's field pose from pixel <-> field correspondences (issue 12):
// the pixels are undistorted with the camera's intrinsics, then
// cv::solvePnP (IPPE for points on one plane, SQPnP otherwise, refined by
// Levenberg-Marquardt) fits x_cam = R(rvec) X_field + tvec. Residuals both
// ways: reprojected field points against the pixels (px), and the pixels
// back-projected onto their points' planes against the field points (mm).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calibrate_config.hpp"
#include "common/rig_file.hpp"

namespace mrt::calibrate {

struct Correspondence {
  cv::Point2d pixel;
  cv::Point3d field;  // mm
};

struct ExtrinsicsResult {
  cv::Vec3d rvec, tvec;
  int points = 0;
  double rms_px = 0, max_px = 0;
  double rms_mm = 0, max_mm = 0;
};

// `cam`'s intrinsics are used, its pose ignored. Throws
// std::invalid_argument for fewer than config.min_known_points points, and
// std::runtime_error when no pose with the camera above the points fits.
ExtrinsicsResult solve_extrinsics(const mrt::tools::CameraCalibration& cam, const std::vector<Correspondence>& points,
                                  const CalibrateConfig& config = kCalibrateConfig);

}  // namespace mrt::calibrate
