// A robot's marker as its camera shows it: drawn at that camera's radius
// scale and squashed by its tilt in the undistorted scene, then moved by its
// lens. The renderer draws with it and the truth reports it.
#pragma once

#include "scene_spec.hpp"
#include "tile_lens.hpp"

namespace mrt::render {

// The camera-dependent part of a marker's look in the undistorted scene.
struct MarkerView {
  int camera = 0;          // the camera whose tile holds the robot's centre
  double radius = 0;       // radius_px * radius_scale[camera]
  double squash = 1;       // cos(tilt): size along the tilt direction over size across
  double dir_x = 1, dir_y = 0;  // that camera's tilt direction (unit)
};
MarkerView marker_view(const SceneSpec& scene, const RobotSpec& robot);

// Offsets from a marker's centre (scene px) -> marker coordinates (units of
// R, MARKER.md's frame) for a marker of this view and heading.
class MarkerMapping {
 public:
  MarkerMapping(const MarkerView& view, double heading);
  void to_marker(double dx, double dy, double& u, double& v) const {
    dx *= inv_radius_;
    dy *= inv_radius_;
    if (unsquash_ != 0) {  // stretch the squashed axis back (skipped untilted: the bytes stay)
      const double t = unsquash_ * (dx * dir_x_ + dy * dir_y_);
      dx += t * dir_x_;
      dy += t * dir_y_;
    }
    u = dx * cos_ + dy * sin_;
    v = -dx * sin_ + dy * cos_;
  }

 private:
  double inv_radius_, unsquash_, dir_x_, dir_y_, cos_, sin_;
};

// The lens of camera k of the scene.
TileLens camera_lens(const SceneSpec& scene, int camera);

// Where the frame shows a robot: the image of its centre, the heading of its
// squashed and distorted forward axis, and its apparent radius, R * s_k
// times the geometric mean of the lens's two local scales (tilt left out).
// Without lens or tilt the scene's own x, y and heading come back as they
// are, bit for bit.
struct ImagePose {
  double x, y, heading, radius;
};
ImagePose image_pose(const SceneSpec& scene, const RobotSpec& robot);

}  // namespace mrt::render
