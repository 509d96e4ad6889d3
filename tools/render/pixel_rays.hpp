// Every pixel of a calibrated camera traced back through its lens: the
// normalised undistorted ray (x/z, y/z) through each pixel corner, computed
// once per camera with cv::undistortPoints, so that the renderer can take
// many samples per pixel (antialiasing) by bilinear interpolation between
// corners instead of undistorting each one (the lens is smooth on a pixel's
// scale: the interpolation is off by ~1e-4 px).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "common/rig_file.hpp"

namespace mrt::render {

class PixelRays {
 public:
  explicit PixelRays(const mrt::tools::CameraCalibration& cam);
  int width() const { return width_; }
  int height() const { return height_; }
  // The ray through image point (x, y) (pixel centres at integers), for
  // -0.5 <= x <= width - 0.5 and likewise y.
  cv::Point2d at(double x, double y) const;

 private:
  int width_, height_;
  std::vector<cv::Point2d> corners_;  // (width + 1) x (height + 1), corner (i, j) at (i - 0.5, j - 0.5)
};

}  // namespace mrt::render
