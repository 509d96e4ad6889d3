#include "intrinsics_calibration.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace mrt::calibrate {

bool find_board_corners(const cv::Mat& grey, const BoardGeometry& board, std::vector<cv::Point2f>& corners,
                        const CalibrateConfig& config) {
  corners.clear();
  const cv::Size pattern(board.cols, board.rows);
  if (!cv::findChessboardCorners(grey, pattern, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return false;
  cv::cornerSubPix(grey, corners, cv::Size(config.subpix_window, config.subpix_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
  return true;
}

std::vector<std::string> poorly_covered_parts(const std::vector<std::vector<cv::Point2f>>& views, cv::Size size,
                                              const CalibrateConfig& config) {
  const int g = config.coverage_grid;
  std::vector<long> count(static_cast<size_t>(g) * g, 0);
  long total = 0;
  for (const auto& v : views)
    for (const cv::Point2f& p : v) {
      const int c = std::clamp(static_cast<int>(p.x * g / size.width), 0, g - 1);
      const int r = std::clamp(static_cast<int>(p.y * g / size.height), 0, g - 1);
      ++count[static_cast<size_t>(r) * g + c];
      ++total;
    }
  static const char* kRows[] = {"top", "middle", "bottom"};
  static const char* kCols[] = {"left", "centre", "right"};
  std::vector<std::string> parts;
  for (int r = 0; r < g; ++r)
    for (int c = 0; c < g; ++c) {
      if (count[static_cast<size_t>(r) * g + c] >= config.min_cell_share * total && total > 0) continue;
      if (g == 3)
        parts.push_back(r == 1 && c == 1 ? std::string("centre") : std::string(kRows[r]) + "-" + kCols[c]);
      else
        parts.push_back("row " + std::to_string(r) + " col " + std::to_string(c));
    }
  return parts;
}

IntrinsicsResult calibrate_intrinsics(const std::vector<std::vector<cv::Point2f>>& views, const BoardGeometry& board,
                                      cv::Size size, bool fit_k3, const CalibrateConfig& config) {
  if (static_cast<int>(views.size()) < config.min_board_views)
    throw std::invalid_argument("too few chessboard views: " + std::to_string(views.size()) +
                                " with the board found, at least " + std::to_string(config.min_board_views) +
                                " needed");
  std::vector<cv::Point3f> object;
  for (int j = 0; j < board.rows; ++j)
    for (int i = 0; i < board.cols; ++i)
      object.emplace_back(static_cast<float>(i * board.square_mm), static_cast<float>(j * board.square_mm), 0.f);
  const std::vector<std::vector<cv::Point3f>> objects(views.size(), object);
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  IntrinsicsResult out;
  out.rms_px = cv::calibrateCamera(objects, views, size, k, d, rvecs, tvecs, fit_k3 ? 0 : cv::CALIB_FIX_K3,
                                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  out.camera_matrix = cv::Matx33d(k);
  d = d.reshape(1, 1);
  for (int i = 0; i < 5; ++i) out.distortion.push_back(i < d.cols ? d.at<double>(0, i) : 0.0);
  for (size_t i = 0; i < rvecs.size(); ++i) {
    out.rvecs.emplace_back(rvecs[i]);
    out.tvecs.emplace_back(tvecs[i]);
  }
  out.poorly_covered = poorly_covered_parts(views, size, config);
  return out;
}

}  // namespace mrt::calibrate
