#include "camera_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>

namespace mrt::tools {

cv::Matx33d camera_matrix_of(const CameraCalibration& cam) {
  const auto& k = cam.camera_matrix;
  return {k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8]};
}

cv::Mat distortion_of(const CameraCalibration& cam) {
  return cv::Mat(cam.distortion, true).reshape(1, 1);
}

cv::Matx33d rotation_of(const CameraCalibration& cam) {
  cv::Matx33d r;
  cv::Rodrigues(cv::Vec3d(cam.rvec[0], cam.rvec[1], cam.rvec[2]), r);
  return r;
}

cv::Vec3d camera_centre(const CameraCalibration& cam) {
  return -(rotation_of(cam).t() * cv::Vec3d(cam.tvec[0], cam.tvec[1], cam.tvec[2]));
}

std::vector<cv::Point2d> project_field_points(const CameraCalibration& cam,
                                              const std::vector<cv::Point3d>& field) {
  std::vector<cv::Point2d> pixels;
  if (field.empty()) return pixels;
  cv::projectPoints(field, cv::Vec3d(cam.rvec[0], cam.rvec[1], cam.rvec[2]),
                    cv::Vec3d(cam.tvec[0], cam.tvec[1], cam.tvec[2]), camera_matrix_of(cam),
                    distortion_of(cam), pixels);
  return pixels;
}

std::vector<cv::Point2d> undistort_to_normalised(const CameraCalibration& cam,
                                                 const std::vector<cv::Point2d>& pixels) {
  std::vector<cv::Point2d> normalised;
  if (pixels.empty()) return normalised;
  cv::undistortPoints(pixels, normalised, camera_matrix_of(cam), distortion_of(cam), cv::noArray(),
                      cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  return normalised;
}

FieldRay::FieldRay(const CameraCalibration& cam)
    : to_field(rotation_of(cam).t()), centre(camera_centre(cam)) {}

std::vector<cv::Point2d> pixels_to_plane(const CameraCalibration& cam,
                                         const std::vector<cv::Point2d>& pixels, double plane_z_mm) {
  const std::vector<cv::Point2d> normalised = undistort_to_normalised(cam, pixels);
  const FieldRay ray(cam);
  std::vector<cv::Point2d> field(normalised.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < normalised.size(); ++i)
    if (!ray.meet_plane(normalised[i].x, normalised[i].y, plane_z_mm, field[i])) field[i] = {nan, nan};
  return field;
}

cv::Vec2d field_half_extent_seen(const RigCalibration& rig) {
  double half_x = 0, half_y = 0;
  for (const auto& cam : rig.cameras) {
    const double w = cam.image_width, h = cam.image_height;
    const std::vector<cv::Point2d> edges = {{w / 2, 0}, {w / 2, h}, {0, h / 2}, {w, h / 2}};
    for (const auto& p : pixels_to_plane(cam, edges, 0.0)) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      half_x = std::max(half_x, std::fabs(p.x));
      half_y = std::max(half_y, std::fabs(p.y));
    }
  }
  return {half_x, half_y};
}

}  // namespace mrt::tools
