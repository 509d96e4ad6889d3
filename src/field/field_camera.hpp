// One calibrated camera: its lens, its place in the field and the markers'
// plane, and the map of a ring found in its image (centre, heading) to the
// field (mm, heading counter-clockwise from +x).
#pragma once

#include "field/field_config.hpp"
#include "field/lens_model.hpp"
#include "field/plane_ray.hpp"

namespace mrt::field {

struct FieldPose {
  double x = 0, y = 0;  // mm on the marker plane
  double heading = 0;   // rad in (-pi, pi], CCW from +x; NaN where the image heading was NaN
  bool valid = false;   // false when the ray misses the marker plane
};

struct FieldCamera {
  int id = 0;
  int width = 0, height = 0;
  LensModel lens;
  CameraPlacement placement;
  double marker_plane_z = 0;    // mm above the floor
  double marker_radius_mm = 0;

  // A ring centre at `pixel` with image heading `heading` (MARKER.md: atan2
  // of the forward direction, y down), `radius_px` its fitted radius: the
  // centre and a point one radius ahead are undistorted and put on the
  // marker plane; the field heading is the direction between them.
  FieldPose map(Point2 pixel, double heading, double radius_px, const FieldConfig &config) const;
  // The ring radius in px of a marker on the plane where the optical axis
  // meets it (what the detector looks for); 0 when the axis misses it.
  double expected_radius_px() const;
  // Distance of a pixel from the nearest image border, px.
  double border_distance(Point2 pixel) const;
};

}  // namespace mrt::field
