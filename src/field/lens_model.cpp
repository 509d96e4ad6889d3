#include "field/lens_model.hpp"

#include <cmath>

namespace mrt::field {

Point2 LensModel::distort(Point2 u) const {
  const double r2 = u.x * u.x + u.y * u.y, r4 = r2 * r2, r6 = r4 * r2;
  const double radial = (1 + k1 * r2 + k2 * r4 + k3 * r6) / (1 + k4 * r2 + k5 * r4 + k6 * r6);
  return {u.x * radial + 2 * p1 * u.x * u.y + p2 * (r2 + 2 * u.x * u.x),
          u.y * radial + p1 * (r2 + 2 * u.y * u.y) + 2 * p2 * u.x * u.y};
}

Point2 LensModel::to_pixel(Point2 d) const { return {fx * d.x + cx, fy * d.y + cy}; }

Point2 LensModel::from_pixel(Point2 p) const { return {(p.x - cx) / fx, (p.y - cy) / fy}; }

// As cv::undistortPoints: x = (x_d - tangential(x)) / radial(x), repeated.
// It converges for every lens whose distortion keeps the image one-to-one
// (each step contracts while the radial factor's slope stays below it).
Point2 LensModel::undistort_pixel(Point2 pixel, int max_iterations, double tolerance) const {
  const Point2 d = from_pixel(pixel);
  Point2 u = d;
  for (int i = 0; i < max_iterations; ++i) {
    const double r2 = u.x * u.x + u.y * u.y, r4 = r2 * r2, r6 = r4 * r2;
    const double inverse_radial = (1 + k4 * r2 + k5 * r4 + k6 * r6) / (1 + k1 * r2 + k2 * r4 + k3 * r6);
    const double dx = 2 * p1 * u.x * u.y + p2 * (r2 + 2 * u.x * u.x);
    const double dy = p1 * (r2 + 2 * u.y * u.y) + 2 * p2 * u.x * u.y;
    const Point2 next{(d.x - dx) * inverse_radial, (d.y - dy) * inverse_radial};
    const double step = std::abs(next.x - u.x) + std::abs(next.y - u.y);
    u = next;
    if (step < tolerance) break;
  }
  return u;
}

}  // namespace mrt::field
