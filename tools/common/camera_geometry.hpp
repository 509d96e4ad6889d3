// A calibrated camera of the rig file as OpenCV models it: field points
// (mm) to pixels through pinhole + distortion, and pixels back to a
// horizontal plane (undistort, then intersect the camera ray with z = const).
// Shared by the renderer's rig scenes and mrt-calibrate.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "rig_file.hpp"

namespace mrt::tools {

// The camera's matrix, distortion and field -> camera pose as cv types.
cv::Matx33d camera_matrix_of(const CameraCalibration& cam);
cv::Mat distortion_of(const CameraCalibration& cam);
cv::Matx33d rotation_of(const CameraCalibration& cam);  // R(rvec): field -> camera
cv::Vec3d camera_centre(const CameraCalibration& cam);  // in the field, mm

// cv::projectPoints of field points (mm) to pixels.
std::vector<cv::Point2d> project_field_points(const CameraCalibration& cam,
                                              const std::vector<cv::Point3d>& field);

// Pixels -> normalised undistorted image coordinates (x/z, y/z in the camera
// frame). cv::undistortPoints' default 5 iterations leave whole pixels of
// error near the corners of a k1 = -0.2 lens, so this iterates to 1e-12.
std::vector<cv::Point2d> undistort_to_normalised(const CameraCalibration& cam,
                                                 const std::vector<cv::Point2d>& pixels);

// Where normalised camera ray (x, y, 1) meets the field plane z = plane_z_mm;
// false when the ray is parallel to it or meets it behind the camera.
struct FieldRay {
  cv::Matx33d to_field;  // R^T
  cv::Vec3d centre;      // camera centre in the field
  explicit FieldRay(const CameraCalibration& cam);
  bool meet_plane(double x, double y, double plane_z_mm, cv::Point2d& field_xy) const {
    const cv::Vec3d d = to_field * cv::Vec3d(x, y, 1.0);
    if (!(d[2] * d[2] > 1e-18)) return false;
    const double t = (plane_z_mm - centre[2]) / d[2];
    if (!(t > 0)) return false;
    field_xy = {centre[0] + t * d[0], centre[1] + t * d[1]};
    return true;
  }
};

// Pixels -> field points on z = plane_z_mm (undistort + ray-plane); a pixel
// whose ray misses the plane gets NaN.
std::vector<cv::Point2d> pixels_to_plane(const CameraCalibration& cam,
                                         const std::vector<cv::Point2d>& pixels, double plane_z_mm);

// Half the extent, mm, of the floor the rig's cameras see: the largest |x|
// and |y| of the floor points under the middles of each camera's image edges
// (its corners, stretched most by the lens, would claim floor only a sliver
// of the image sees). For the SSL geometry's field size and overlay grids.
cv::Vec2d field_half_extent_seen(const RigCalibration& rig);

}  // namespace mrt::tools
