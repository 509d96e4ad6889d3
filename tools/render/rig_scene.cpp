#include "rig_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/camera_geometry.hpp"
#include "floor_texture.hpp"
#include "marker_model.hpp"
#include "rng.hpp"
#include "supersampling.hpp"

namespace mrt::render {
namespace {

constexpr double kFloorMmPerTexel = 5;  // floor texture resolution, coarser where a side would pass:
constexpr int kFloorMaxTexels = 4096;   // texels per side
constexpr double kFloorMarginMm = 3000;  // texture beyond the field, for cameras that see past it
constexpr double kMinCentreGap = 2.2;   // robot centres at least this many R apart
constexpr int kRingPoints = 32;         // ring outline points for bounding boxes and "wholly inside"

using Image = cv::Mat_<cv::Vec3f>;

// Field offset from the marker centre -> marker coordinates (units of R,
// +u forward, +v to the robot's right: on a floor seen from above with y up,
// right of heading h is (sin h, -cos h)).
struct FieldMarkerMapping {
  double cx, cy, inv_r, c, s;
  FieldMarkerMapping(const FieldRobot& r, double radius_mm)
      : cx(r.x_mm), cy(r.y_mm), inv_r(1 / radius_mm), c(std::cos(r.heading)), s(std::sin(r.heading)) {}
  void to_marker(const cv::Point2d& p, double& u, double& v) const {
    const double dx = (p.x - cx) * inv_r, dy = (p.y - cy) * inv_r;
    u = dx * c + dy * s;
    v = dx * s - dy * c;
  }
};

std::vector<cv::Point3d> ring_outline(const FieldRobot& r, double radius_mm, double height_mm) {
  std::vector<cv::Point3d> pts;
  for (int k = 0; k < kRingPoints; ++k) {
    const double a = 2 * M_PI * k / kRingPoints;
    pts.emplace_back(r.x_mm + radius_mm * std::cos(a), r.y_mm + radius_mm * std::sin(a), height_mm);
  }
  return pts;
}

// Whether the camera sees field point p in front of it.
bool in_front(const mrt::tools::CameraCalibration& cam, const cv::Point3d& p) {
  const cv::Vec3d x = mrt::tools::rotation_of(cam) * cv::Vec3d(p.x, p.y, p.z) +
                      cv::Vec3d(cam.tvec[0], cam.tvec[1], cam.tvec[2]);
  return x[2] > 0;
}

void paint_marker(Image& img, const FieldScene& s, const FieldRobot& r, const mrt::tools::CameraCalibration& cam,
                  const PixelRays& rays, const mrt::tools::FieldRay& field_ray) {
  const double h = s.marker_height_mm;
  if (!in_front(cam, {r.x_mm, r.y_mm, h})) return;
  // The box of the ring's image (outline a little outside R for the edge's blur).
  const std::vector<cv::Point2d> outline =
      mrt::tools::project_field_points(cam, ring_outline(r, 1.2 * s.marker_radius_mm, h));
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  for (const cv::Point2d& p : outline) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const int ix0 = std::max(0, static_cast<int>(std::floor(x0)) - 1);
  const int ix1 = std::min(img.cols - 1, static_cast<int>(std::ceil(x1)) + 1);
  const int iy0 = std::max(0, static_cast<int>(std::floor(y0)) - 1);
  const int iy1 = std::min(img.rows - 1, static_cast<int>(std::ceil(y1)) + 1);
  if (ix0 > ix1 || iy0 > iy1) return;
  const FieldMarkerMapping mapping(r, s.marker_radius_mm);
  Rgb colour{};
  auto sample = [&](double x, double y, const cv::Vec3f& under) {
    const cv::Point2d ray = rays.at(x, y);
    cv::Point2d p;
    if (!field_ray.meet_plane(ray.x, ray.y, h, p)) return under;
    double u, v;
    mapping.to_marker(p, u, v);
    return marker_part_colour(marker_part_at(u, v, r.id), r.color, colour) ? cv::Vec3f(colour.r, colour.g, colour.b)
                                                                          : under;
  };
  for (int y = iy0; y <= iy1; ++y)
    for (int x = ix0; x <= ix1; ++x) {
      const cv::Point2d ray = rays.at(x, y), ray_x = rays.at(x + 1, y);
      cv::Point2d p, px;
      if (!field_ray.meet_plane(ray.x, ray.y, h, p) || !field_ray.meet_plane(ray_x.x, ray_x.y, h, px)) continue;
      double u, v;
      mapping.to_marker(p, u, v);
      // Half a pixel diagonal on the marker plane, in R (tilt stretches it a little: 1.5 x).
      const double margin = 1.1 * std::hypot(px.x - p.x, px.y - p.y) * mapping.inv_r;
      if (u * u + v * v > (1 + margin) * (1 + margin)) continue;
      cv::Vec3f& out = img(y, x);
      if (marker_point_is_deep(u, v, r.id, margin)) {
        out = sample(x, y, out);
        continue;
      }
      cv::Vec3f acc(0, 0, 0);
      for (int j = 0; j < kSamplesPerPixelSide; ++j)
        for (int i = 0; i < kSamplesPerPixelSide; ++i)
          acc += sample(x + sample_offset(i), y + sample_offset(j), out);
      out = acc * kSampleWeight;
    }
}

}  // namespace

FieldFloor::FieldFloor(const FieldScene& s)
    : x0_(-s.field_x_mm / 2 - kFloorMarginMm),
      y0_(-s.field_y_mm / 2 - kFloorMarginMm),
      mm_per_texel_(std::max(kFloorMmPerTexel,
                             (std::max(s.field_x_mm, s.field_y_mm) + 2 * kFloorMarginMm) / (kFloorMaxTexels - 1))) {
  w_ = static_cast<int>(std::ceil((s.field_x_mm + 2 * kFloorMarginMm) / mm_per_texel_)) + 1;
  h_ = static_cast<int>(std::ceil((s.field_y_mm + 2 * kFloorMarginMm) / mm_per_texel_)) + 1;
  fill_floor(texels_, w_, h_, s.floor_level, s.floor_texture, s.seed);
}

float FieldFloor::at(double x_mm, double y_mm) const {
  const double gx = std::clamp((x_mm - x0_) / mm_per_texel_, 0.0, w_ - 1.001);
  const double gy = std::clamp((y_mm - y0_) / mm_per_texel_, 0.0, h_ - 1.001);
  const int i = static_cast<int>(gx), j = static_cast<int>(gy);
  const float fx = static_cast<float>(gx - i), fy = static_cast<float>(gy - j);
  const float* r0 = &texels_[static_cast<size_t>(j) * w_ + i];
  const float* r1 = r0 + w_;
  return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
}

FieldScene random_field_scene(double field_x_mm, double field_y_mm, double marker_radius_mm,
                              double marker_height_mm, int robots, uint64_t seed) {
  if (robots < 0 || robots > 128) throw std::invalid_argument("rig scene: robots must be 0..128");
  if (!(marker_radius_mm > 0) || !(field_x_mm > 3 * marker_radius_mm) || !(field_y_mm > 3 * marker_radius_mm))
    throw std::invalid_argument("rig scene: the field must be larger than 3 marker radii");
  FieldScene s;
  s.field_x_mm = field_x_mm;
  s.field_y_mm = field_y_mm;
  s.marker_radius_mm = marker_radius_mm;
  s.marker_height_mm = marker_height_mm;
  s.seed = seed;
  Rng rng = Rng::stream(seed, 0xF1E1Dull);
  std::vector<int> ids(robots);
  std::iota(ids.begin(), ids.end(), 0);
  for (int i = robots - 1; i > 0; --i) std::swap(ids[i], ids[rng.below(i + 1)]);
  const double r = marker_radius_mm, gap = kMinCentreGap * r;
  const double mx = field_x_mm / 2 - 1.5 * r, my = field_y_mm / 2 - 1.5 * r;
  for (int n = 0; n < robots; ++n) {
    FieldRobot robot;
    robot.id = ids[n] % 64;
    robot.color = ids[n] < 64 ? MRT_COLOR_RED : MRT_COLOR_BLUE;
    // Rounded as the truth files write them, so that truth and image agree exactly.
    robot.heading = std::round(rng.uniform(-M_PI, M_PI) * 1e6) * 1e-6;
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      robot.x_mm = std::round(rng.uniform(-mx, mx) * 1e3) * 1e-3;
      robot.y_mm = std::round(rng.uniform(-my, my) * 1e3) * 1e-3;
      placed = std::none_of(s.robots.begin(), s.robots.end(), [&](const FieldRobot& o) {
        return std::hypot(o.x_mm - robot.x_mm, o.y_mm - robot.y_mm) < gap;
      });
    }
    if (!placed) throw std::invalid_argument("rig scene: the robots do not fit on the field 2.2 R apart");
    s.robots.push_back(robot);
  }
  return s;
}

RenderedFrame render_rig_camera(const FieldScene& s, const FieldFloor& floor, const mrt::tools::CameraCalibration& cam,
                                const PixelRays& rays, const SensorSpec& sensor) {
  const mrt::tools::FieldRay field_ray(cam);
  Image img(cam.image_height, cam.image_width);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Point2d ray = rays.at(x, y);
      cv::Point2d p;
      const float level = field_ray.meet_plane(ray.x, ray.y, 0.0, p) ? floor.at(p.x, p.y) : 0.0f;
      img(y, x) = {level, level, level};
    }
  for (const FieldRobot& r : s.robots) paint_marker(img, s, r, cam, rays, field_ray);
  return sensor_mosaic(img, sensor);
}

mrt::tools::Truth camera_truth(const FieldScene& s, const mrt::tools::CameraCalibration& cam, mrt_bayer bayer) {
  mrt::tools::Truth t;
  t.width = cam.image_width;
  t.height = cam.image_height;
  t.bayer = bayer;
  const double depth = mrt::tools::camera_centre(cam)[2] - s.marker_height_mm;
  t.radius_px = std::sqrt(cam.camera_matrix[0] * cam.camera_matrix[4]) * s.marker_radius_mm / depth;
  const double h = s.marker_height_mm, step = 0.01 * s.marker_radius_mm;
  for (const FieldRobot& r : s.robots) {
    std::vector<cv::Point3d> pts = ring_outline(r, s.marker_radius_mm, h);
    if (!std::all_of(pts.begin(), pts.end(), [&](const cv::Point3d& p) { return in_front(cam, p); })) continue;
    pts.emplace_back(r.x_mm, r.y_mm, h);
    pts.emplace_back(r.x_mm + step * std::cos(r.heading), r.y_mm + step * std::sin(r.heading), h);
    const std::vector<cv::Point2d> px = mrt::tools::project_field_points(cam, pts);
    bool inside = true;
    double radius = 0;
    const cv::Point2d centre = px[kRingPoints], ahead = px[kRingPoints + 1];
    for (int k = 0; k < kRingPoints; ++k) {
      inside = inside && px[k].x >= 0 && px[k].y >= 0 && px[k].x <= cam.image_width - 1 &&
               px[k].y <= cam.image_height - 1;
      radius += std::hypot(px[k].x - centre.x, px[k].y - centre.y) / kRingPoints;
    }
    if (!inside) continue;
    mrt::tools::TruthRobot tr;
    tr.id = r.id + (r.color == MRT_COLOR_BLUE ? 64 : 0);
    tr.color = r.color;
    tr.x = centre.x;
    tr.y = centre.y;
    tr.heading = std::atan2(ahead.y - centre.y, ahead.x - centre.x);
    tr.radius = radius;
    t.robots.push_back(tr);
  }
  return t;
}

std::string field_truth_json(const FieldScene& s, mrt_bayer bayer) {
  auto round_to = [](double v, double unit) { return std::round(v / unit) * unit; };
  nlohmann::ordered_json j;
  j["marker_radius_mm"] = s.marker_radius_mm;
  j["marker_height_mm"] = s.marker_height_mm;
  j["bayer"] = mrt_bayer_name(bayer);
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const FieldRobot& r : s.robots) {
    nlohmann::ordered_json o;
    o["id"] = r.id + (r.color == MRT_COLOR_BLUE ? 64 : 0);
    o["color"] = mrt::tools::color_name(r.color);
    o["heading"] = round_to(r.heading, 1e-6);
    o["field"] = {{"x", round_to(r.x_mm, 1e-3)}, {"y", round_to(r.y_mm, 1e-3)}, {"heading", round_to(r.heading, 1e-6)}};
    robots.push_back(o);
  }
  j["robots"] = robots;
  return j.dump() + "\n";
}

}  // namespace mrt::render
