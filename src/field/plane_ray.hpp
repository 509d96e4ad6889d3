// A camera's place in the field (OpenCV's extrinsics: x_cam = R X + t, mm)
// and the ray through an undistorted image point, intersected with a
// horizontal plane z = const (the markers' plane: marker height parallax).
#pragma once

#include <array>

#include "field/lens_model.hpp"

namespace mrt::field {

struct Point3 {
  double x = 0, y = 0, z = 0;
};

// Rodrigues: rotation vector -> row-major 3 x 3 rotation matrix.
std::array<double, 9> rotation_from_rvec(const std::array<double, 3> &rvec);

struct CameraPlacement {
  std::array<double, 9> rotation{};  // field -> camera, row-major
  Point3 centre;                     // the camera centre in the field, -R^T t

  static CameraPlacement from_rvec_tvec(const std::array<double, 3> &rvec, const std::array<double, 3> &tvec);
  // The ray's direction in the field for an undistorted normalised point.
  Point3 ray_direction(Point2 undistorted) const;
  // Where the ray through `undistorted` meets the plane z = plane_z; false
  // when it does not (parallel, or the plane is behind the camera).
  bool intersect_plane(Point2 undistorted, double plane_z, Point3 &out) const;
  // Field point -> camera frame.
  Point3 to_camera(Point3 field) const;
};

}  // namespace mrt::field
