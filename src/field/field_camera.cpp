#include "field/field_camera.hpp"

#include <algorithm>
#include <cmath>

namespace mrt::field {

FieldPose FieldCamera::map(Point2 pixel, double heading, double radius_px, const FieldConfig &config) const {
  FieldPose out;
  Point3 centre;
  if (!placement.intersect_plane(lens.undistort_pixel(pixel, config.undistort_max_iterations,
                                                      config.undistort_tolerance),
                                 marker_plane_z, centre))
    return out;
  out.x = centre.x;
  out.y = centre.y;
  out.valid = true;
  if (std::isnan(heading)) {
    out.heading = std::nan("");
    return out;
  }
  // A point one ring radius ahead: far enough that its pixel rounding does
  // not matter, near enough that the lens bends the segment little.
  const double reach = std::max(radius_px, 1.0);
  const Point2 ahead_px{pixel.x + reach * std::cos(heading), pixel.y + reach * std::sin(heading)};
  Point3 ahead;
  if (!placement.intersect_plane(lens.undistort_pixel(ahead_px, config.undistort_max_iterations,
                                                      config.undistort_tolerance),
                                 marker_plane_z, ahead)) {
    out.heading = std::nan("");
    return out;
  }
  out.heading = std::atan2(ahead.y - centre.y, ahead.x - centre.x);
  if (out.heading <= -M_PI) out.heading += 2 * M_PI;
  return out;
}

double FieldCamera::expected_radius_px() const {
  Point3 on_axis;
  if (!placement.intersect_plane({0, 0}, marker_plane_z, on_axis)) return 0;
  const Point3 c = placement.to_camera(on_axis);
  const Point2 centre_px = lens.project({c.x / c.z, c.y / c.z});
  // The mean distance of the projected rim from the projected centre.
  constexpr int kRimPoints = 16;
  double sum = 0;
  for (int i = 0; i < kRimPoints; ++i) {
    const double a = 2 * M_PI * i / kRimPoints;
    const Point3 rim = placement.to_camera(
        {on_axis.x + marker_radius_mm * std::cos(a), on_axis.y + marker_radius_mm * std::sin(a), marker_plane_z});
    if (!(rim.z > 0)) return 0;
    const Point2 p = lens.project({rim.x / rim.z, rim.y / rim.z});
    sum += std::hypot(p.x - centre_px.x, p.y - centre_px.y);
  }
  return sum / kRimPoints;
}

double FieldCamera::border_distance(Point2 p) const {
  return std::min({p.x + 0.5, p.y + 0.5, width - 0.5 - p.x, height - 0.5 - p.y});
}

}  // namespace mrt::field
