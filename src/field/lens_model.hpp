// OpenCV's pinhole camera with its distortion model (k1 k2 p1 p2 [k3 [k4 k5
// k6]]): the forward map from normalised camera coordinates to pixels and
// its iterative inverse, in plain C++ (libmrt has no OpenCV; the tests hold
// both to cv::projectPoints and cv::undistortPoints).
#pragma once

#include <array>

namespace mrt::field {

struct Point2 {
  double x = 0, y = 0;
};

struct LensModel {
  // The camera matrix's fx, fy, cx, cy; its skew term is not used, as
  // cv::projectPoints and cv::undistortPoints do not use it (a rig file
  // means what OpenCV makes of it).
  double fx = 1, fy = 1, cx = 0, cy = 0;
  // OpenCV's order; terms a 4- or 5-term model lacks are 0.
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0, k4 = 0, k5 = 0, k6 = 0;

  // Normalised camera point (x/z, y/z) -> distorted normalised point.
  Point2 distort(Point2 undistorted) const;
  // Distorted normalised point -> pixel, through the camera matrix.
  Point2 to_pixel(Point2 distorted) const;
  // Pixel -> distorted normalised point (the camera matrix inverted).
  Point2 from_pixel(Point2 pixel) const;
  // Pixel -> undistorted normalised point: the point cv::undistortPoints'
  // fixed-point iteration converges to, by Newton's method, until a step is
  // below `tolerance` or after `max_iterations` steps.
  Point2 undistort_pixel(Point2 pixel, int max_iterations, double tolerance) const;
  // OpenCV's own fixed-point iteration from a distorted normalised point
  // (the fallback where Newton's step is not finite).
  Point2 undistort_fixed_point(Point2 distorted, int max_iterations, double tolerance) const;
  // Undistorted normalised point -> pixel (cv::projectPoints' last steps).
  Point2 project(Point2 undistorted) const { return to_pixel(distort(undistorted)); }
};

}  // namespace mrt::field
