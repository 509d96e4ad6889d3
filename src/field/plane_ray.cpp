#include "field/plane_ray.hpp"

#include <cmath>

namespace mrt::field {

std::array<double, 9> rotation_from_rvec(const std::array<double, 3> &r) {
  const double theta = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  if (theta < 1e-15) return {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double kx = r[0] / theta, ky = r[1] / theta, kz = r[2] / theta;
  const double c = std::cos(theta), s = std::sin(theta), v = 1 - c;
  return {c + kx * kx * v,      kx * ky * v - kz * s, kx * kz * v + ky * s,
          ky * kx * v + kz * s, c + ky * ky * v,      ky * kz * v - kx * s,
          kz * kx * v - ky * s, kz * ky * v + kx * s, c + kz * kz * v};
}

CameraPlacement CameraPlacement::from_rvec_tvec(const std::array<double, 3> &rvec, const std::array<double, 3> &t) {
  CameraPlacement p;
  p.rotation = rotation_from_rvec(rvec);
  const auto &R = p.rotation;
  // C = -R^T t
  p.centre = {-(R[0] * t[0] + R[3] * t[1] + R[6] * t[2]), -(R[1] * t[0] + R[4] * t[1] + R[7] * t[2]),
              -(R[2] * t[0] + R[5] * t[1] + R[8] * t[2])};
  return p;
}

Point3 CameraPlacement::ray_direction(Point2 u) const {
  const auto &R = rotation;  // R^T (x, y, 1)
  return {R[0] * u.x + R[3] * u.y + R[6], R[1] * u.x + R[4] * u.y + R[7], R[2] * u.x + R[5] * u.y + R[8]};
}

bool CameraPlacement::intersect_plane(Point2 undistorted, double plane_z, Point3 &out) const {
  const Point3 d = ray_direction(undistorted);
  if (std::abs(d.z) < 1e-12) return false;
  const double s = (plane_z - centre.z) / d.z;
  if (!(s > 0)) return false;  // behind the camera
  out = {centre.x + s * d.x, centre.y + s * d.y, plane_z};
  return true;
}

Point3 CameraPlacement::to_camera(Point3 X) const {
  const auto &R = rotation;
  const Point3 d{X.x - centre.x, X.y - centre.y, X.z - centre.z};  // R (X - C) = R X + t
  return {R[0] * d.x + R[1] * d.y + R[2] * d.z, R[3] * d.x + R[4] * d.y + R[5] * d.z,
          R[6] * d.x + R[7] * d.y + R[8] * d.z};
}

}  // namespace mrt::field
