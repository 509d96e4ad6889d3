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

// The root cv::undistortPoints converges to (its fixed point x = (x_d -
// tangential(x)) / radial(x)), found by Newton's method on distort(x) = x_d
// with the model's analytic Jacobian: a handful of steps to 1e-12 where the
// fixed point needs dozens at a strong lens' corners. Starts from x_d; a
// step that leaves the finite numbers (a singular Jacobian far outside any
// image) falls back to the fixed-point iteration.
Point2 LensModel::undistort_pixel(Point2 pixel, int max_iterations, double tolerance) const {
  const Point2 d = from_pixel(pixel);
  Point2 u = d;
  for (int i = 0; i < max_iterations; ++i) {
    const double x = u.x, y = u.y, r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
    const double a = 1 + k1 * r2 + k2 * r4 + k3 * r6, b = 1 + k4 * r2 + k5 * r4 + k6 * r6;
    const double da = k1 + 2 * k2 * r2 + 3 * k3 * r4, db = k4 + 2 * k5 * r2 + 3 * k6 * r4;
    const double radial = a / b, dradial = (da * b - a * db) / (b * b);  // d radial / d r2
    const double ex = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x) - d.x;
    const double ey = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y - d.y;
    const double jxx = radial + 2 * x * x * dradial + 2 * p1 * y + 6 * p2 * x;
    const double jxy = 2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y;
    const double jyy = radial + 2 * y * y * dradial + 6 * p1 * y + 2 * p2 * x;
    const double det = jxx * jyy - jxy * jxy;
    const double sx = (jyy * ex - jxy * ey) / det, sy = (jxx * ey - jxy * ex) / det;
    if (!std::isfinite(sx) || !std::isfinite(sy)) return undistort_fixed_point(d, max_iterations, tolerance);
    u.x -= sx;
    u.y -= sy;
    if (std::abs(sx) + std::abs(sy) < tolerance) break;
  }
  return u;
}

// As cv::undistortPoints: x = (x_d - tangential(x)) / radial(x), repeated.
Point2 LensModel::undistort_fixed_point(Point2 d, int max_iterations, double tolerance) const {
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
