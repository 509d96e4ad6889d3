// One camera's intrinsics from chessboard views (issue 12): corners found
// with cv::findChessboardCorners and refined with cv::cornerSubPix, then
// cv::calibrateCamera; how well the corners cover the image, cell by cell of
// a coarse grid, since a lens model fitted to the centre alone extrapolates
// badly to the corners.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calibrate_config.hpp"

namespace mrt::calibrate {

struct BoardGeometry {
  int cols = 9, rows = 6;  // inner corners (OpenCV's pattern size)
  double square_mm = 40;
};

// The board's corners in `grey`, sub-pixel; false when the whole board is not found.
bool find_board_corners(const cv::Mat& grey, const BoardGeometry& board, std::vector<cv::Point2f>& corners,
                        const CalibrateConfig& config = kCalibrateConfig);

struct IntrinsicsResult {
  cv::Matx33d camera_matrix;
  std::vector<double> distortion;  // k1 k2 p1 p2 k3
  double rms_px = 0;               // calibrateCamera's reprojection RMS
  std::vector<cv::Vec3d> rvecs, tvecs;  // board -> camera per view
  // Parts of the image (e.g. "top-left") where the corners are sparse.
  std::vector<std::string> poorly_covered;
};

// calibrateCamera on the views' corners (k3 fixed at 0 unless `fit_k3`).
// Throws std::invalid_argument for fewer than config.min_board_views views.
IntrinsicsResult calibrate_intrinsics(const std::vector<std::vector<cv::Point2f>>& views, const BoardGeometry& board,
                                      cv::Size image_size, bool fit_k3,
                                      const CalibrateConfig& config = kCalibrateConfig);

// The grid cells (named "top-left" .. "bottom-right" on a 3 x 3 grid, else
// "row R col C") holding fewer than min_cell_share of the corners.
std::vector<std::string> poorly_covered_parts(const std::vector<std::vector<cv::Point2f>>& views, cv::Size image_size,
                                              const CalibrateConfig& config = kCalibrateConfig);

}  // namespace mrt::calibrate
