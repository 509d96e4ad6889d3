#include "extrinsics_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

#include "common/camera_geometry.hpp"

namespace mrt::calibrate {

ExtrinsicsResult solve_extrinsics(const mrt::tools::CameraCalibration& cam, const std::vector<Correspondence>& points,
                                  const CalibrateConfig& config) {
  const int n = static_cast<int>(points.size());
  if (n < config.min_known_points)
    throw std::invalid_argument("too few known points: " + std::to_string(n) + ", at least " +
                                std::to_string(config.min_known_points) + " needed");
  std::vector<cv::Point2d> pixels;
  std::vector<cv::Point3d> field;
  bool coplanar = true;
  for (const Correspondence& c : points) {
    pixels.push_back(c.pixel);
    field.push_back(c.field);
    coplanar = coplanar && c.field.z == points[0].field.z;
  }
  const std::vector<cv::Point2d> normalised = mrt::tools::undistort_to_normalised(cam, pixels);
  const cv::Matx33d identity = cv::Matx33d::eye();
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(field, normalised, identity, cv::noArray(), rvec, tvec, false,
                    coplanar ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_SQPNP))
    throw std::runtime_error("solvePnP found no pose for these points");
  cv::solvePnPRefineLM(field, normalised, identity, cv::noArray(), rvec, tvec,
                       cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  ExtrinsicsResult out;
  out.rvec = rvec;
  out.tvec = tvec;
  out.points = n;
  mrt::tools::CameraCalibration posed = cam;
  for (int i = 0; i < 3; ++i) {
    posed.rvec[i] = rvec[i];
    posed.tvec[i] = tvec[i];
  }
  const cv::Vec3d centre = mrt::tools::camera_centre(posed);
  if (!std::all_of(field.begin(), field.end(), [&](const cv::Point3d& p) { return centre[2] > p.z; }))
    throw std::runtime_error("the fitted pose puts the camera below the points (mirrored or inconsistent points)");
  const std::vector<cv::Point2d> reprojected = mrt::tools::project_field_points(posed, field);
  const mrt::tools::FieldRay ray(posed);
  double sum_px = 0, sum_mm = 0;
  for (int i = 0; i < n; ++i) {
    const double e_px = std::hypot(reprojected[i].x - pixels[i].x, reprojected[i].y - pixels[i].y);
    cv::Point2d on_plane;
    if (!ray.meet_plane(normalised[i].x, normalised[i].y, field[i].z, on_plane))
      throw std::runtime_error("a point's ray misses its plane under the fitted pose");
    const double e_mm = std::hypot(on_plane.x - field[i].x, on_plane.y - field[i].y);
    sum_px += e_px * e_px;
    sum_mm += e_mm * e_mm;
    out.max_px = std::max(out.max_px, e_px);
    out.max_mm = std::max(out.max_mm, e_mm);
  }
  out.rms_px = std::sqrt(sum_px / n);
  out.rms_mm = std::sqrt(sum_mm / n);
  return out;
}

}  // namespace mrt::calibrate
