#include "marker_view.hpp"

#include <cmath>

namespace mrt::render {

MarkerView marker_view(const SceneSpec& s, const RobotSpec& r) {
  MarkerView v;
  v.camera = camera_at(s.width, s.height, r.x, r.y);
  v.radius = s.radius_px * s.radius_scale[v.camera];
  v.squash = std::cos(s.tilt_deg * M_PI / 180.0);
  v.dir_x = std::cos(s.tilt_direction[v.camera]);
  v.dir_y = std::sin(s.tilt_direction[v.camera]);
  return v;
}

MarkerMapping::MarkerMapping(const MarkerView& view, double heading)
    : inv_radius_(1.0 / view.radius),
      unsquash_(1.0 / view.squash - 1.0),
      dir_x_(view.dir_x),
      dir_y_(view.dir_y),
      cos_(std::cos(heading)),
      sin_(std::sin(heading)) {}

TileLens camera_lens(const SceneSpec& s, int camera) {
  return TileLens(camera_tile(s.width, s.height, camera), s.distortion[camera]);
}

ImagePose image_pose(const SceneSpec& s, const RobotSpec& r) {
  const MarkerView view = marker_view(s, r);
  const TileLens lens = camera_lens(s, view.camera);
  ImagePose p{r.x, r.y, r.heading, view.radius};
  if (lens.is_identity() && view.squash == 1) return p;
  lens.distort(r.x, r.y, p.x, p.y);
  // Forward axis: squashed along the tilt direction, then through the lens.
  double fx = std::cos(r.heading), fy = std::sin(r.heading);
  const double along = (1 - view.squash) * (fx * view.dir_x + fy * view.dir_y);
  fx -= along * view.dir_x;
  fy -= along * view.dir_y;
  double j[4];
  lens.jacobian(r.x, r.y, j);
  p.heading = std::atan2(j[2] * fx + j[3] * fy, j[0] * fx + j[1] * fy);
  p.radius *= std::sqrt(j[0] * j[3] - j[1] * j[2]);
  return p;
}

}  // namespace mrt::render
