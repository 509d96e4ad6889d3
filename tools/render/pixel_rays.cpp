#include "pixel_rays.hpp"

#include <algorithm>
#include <cmath>

#include "common/camera_geometry.hpp"

namespace mrt::render {

PixelRays::PixelRays(const mrt::tools::CameraCalibration& cam)
    : width_(cam.image_width), height_(cam.image_height) {
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<size_t>(width_ + 1) * (height_ + 1));
  for (int j = 0; j <= height_; ++j)
    for (int i = 0; i <= width_; ++i) pixels.emplace_back(i - 0.5, j - 0.5);
  corners_ = mrt::tools::undistort_to_normalised(cam, pixels);
}

cv::Point2d PixelRays::at(double x, double y) const {
  const double gx = std::clamp(x + 0.5, 0.0, static_cast<double>(width_));
  const double gy = std::clamp(y + 0.5, 0.0, static_cast<double>(height_));
  const int i = std::min(static_cast<int>(gx), width_ - 1), j = std::min(static_cast<int>(gy), height_ - 1);
  const double fx = gx - i, fy = gy - j;
  const size_t stride = static_cast<size_t>(width_) + 1, at = j * stride + i;
  const cv::Point2d& a = corners_[at];
  const cv::Point2d& b = corners_[at + 1];
  const cv::Point2d& c = corners_[at + stride];
  const cv::Point2d& d = corners_[at + stride + 1];
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

}  // namespace mrt::render
