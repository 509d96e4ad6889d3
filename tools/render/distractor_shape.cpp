#include "distractor_shape.hpp"

#include <algorithm>
#include <cmath>

namespace mrt::render {

double distractor_distance(const Distractor& d, double x, double y) {
  double dx = x - d.x, dy = y - d.y;
  if (d.kind == Distractor::Disc) return std::hypot(dx, dy) - d.a;
  double c = std::cos(d.angle), s = std::sin(d.angle);
  double qx = dx * c + dy * s, qy = -dx * s + dy * c;
  if (d.kind == Distractor::Line) {
    double t = std::clamp(qx, -d.a, d.a);
    return std::hypot(qx - t, qy) - d.b;
  }
  double ex = std::fabs(qx) - d.a, ey = std::fabs(qy) - d.b;
  double outside = std::hypot(std::max(ex, 0.0), std::max(ey, 0.0));
  return outside + std::min(std::max(ex, ey), 0.0);
}

double distractor_extent(const Distractor& d) {
  if (d.kind == Distractor::Disc) return d.a;
  return std::hypot(d.a + (d.kind == Distractor::Line ? d.b : 0.0), d.b);
}

}  // namespace mrt::render
