// The field mapping of src/field (issue 12) against OpenCV, which libmrt
// does not link: Rodrigues, projectPoints, undistortPoints; the marker
// plane's ray intersection, a robot's field pose from its image, the ring
// radius a camera sees, and the fusion of overlapping cameras' sightings.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>

#include "field/field_camera.hpp"
#include "field/overlap_fusion.hpp"

using namespace mrt::field;

namespace {

// rig4's camera 0 (shared/testdata/rig4/rig.yaml): 1024², k1 -0.195, tilted.
struct Rig4Camera0 {
  cv::Matx33d K{817.27070070442664, 0, 509.67238648185366, 0, 817.27070070442664, 514.69018974073344, 0, 0, 1};
  std::vector<double> dist{-0.19506967376049036, 0.03, 0, 0, 0};
  cv::Vec3d rvec{3.0897983783254883, 0.10268094060368956, -0.065651340749426329};
  cv::Vec3d tvec{1526.3285041143986, 1777.2967816979437, 3192.0529068263145};
};

LensModel lens_of(const cv::Matx33d &K, const std::vector<double> &d) {
  LensModel l;
  l.fx = K(0, 0);
  l.cx = K(0, 2);
  l.fy = K(1, 1);
  l.cy = K(1, 2);
  double t[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < d.size(); ++i) t[i] = d[i];
  l.k1 = t[0], l.k2 = t[1], l.p1 = t[2], l.p2 = t[3], l.k3 = t[4], l.k4 = t[5], l.k5 = t[6], l.k6 = t[7];
  return l;
}

FieldCamera camera0(double plane_z = 100) {
  Rig4Camera0 c;
  FieldCamera f;
  f.width = f.height = 1024;
  f.lens = lens_of(c.K, c.dist);
  f.placement = CameraPlacement::from_rvec_tvec({c.rvec[0], c.rvec[1], c.rvec[2]}, {c.tvec[0], c.tvec[1], c.tvec[2]});
  f.marker_plane_z = plane_z;
  f.marker_radius_mm = 50;
  return f;
}

cv::Point2d project_cv(const cv::Point3d &X, const Rig4Camera0 &c) {
  std::vector<cv::Point2d> out;
  cv::projectPoints(std::vector<cv::Point3d>{X}, c.rvec, c.tvec, c.K, c.dist, out);
  return out[0];
}

const FieldConfig kConfig;

}  // namespace

TEST_CASE("rotation_from_rvec is cv::Rodrigues", "[field]") {
  for (const cv::Vec3d &r : {cv::Vec3d(0, 0, 0), cv::Vec3d(1e-9, 0, 0), cv::Vec3d(0.3, -0.2, 0.1),
                            cv::Vec3d(3.0897983783254883, 0.10268094060368956, -0.065651340749426329),
                            cv::Vec3d(-3.1354214281067239, -0.0012478342373610858, 0.055164342860412753)}) {
    cv::Matx33d R;
    cv::Rodrigues(r, R);
    const auto mine = rotation_from_rvec({r[0], r[1], r[2]});
    for (int i = 0; i < 9; ++i) CHECK(mine[i] == Approx(R(i / 3, i % 3)).margin(1e-12));
  }
}

TEST_CASE("LensModel::project is cv::projectPoints for 4, 5 and 8 terms, a skew term ignored as there", "[field]") {
  const cv::Matx33d K{820, 0.7, 511.3, 0, 818, 505.9, 0, 0, 1};
  for (const std::vector<double> &d : {std::vector<double>{-0.2, 0.05, 0.001, -0.002},
                                       std::vector<double>{-0.17, 0.03, 0.0005, 0.0007, -0.004},
                                       std::vector<double>{0.1, -0.05, 0.001, -0.001, 0.002, 0.3, -0.02, 0.01}}) {
    const LensModel lens = lens_of(K, d);
    std::vector<cv::Point3d> pts;
    for (double x = -0.6; x <= 0.6; x += 0.15)
      for (double y = -0.6; y <= 0.6; y += 0.15) pts.emplace_back(x, y, 1.0);
    std::vector<cv::Point2d> cv_px;
    cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, d, cv_px);
    for (size_t i = 0; i < pts.size(); ++i) {
      const Point2 p = lens.project({pts[i].x, pts[i].y});
      CHECK(p.x == Approx(cv_px[i].x).margin(1e-9));
      CHECK(p.y == Approx(cv_px[i].y).margin(1e-9));
    }
  }
}

TEST_CASE("LensModel::undistort_pixel is cv::undistortPoints run to convergence, and inverts project", "[field]") {
  const Rig4Camera0 c;
  const LensModel lens = lens_of(c.K, c.dist);
  std::vector<cv::Point2d> px;
  for (double u = 0; u <= 1023; u += 73) {
    for (double v = 0; v <= 1023; v += 73) px.emplace_back(u, v);
    px.emplace_back(u, 1023);
  }
  px.emplace_back(1023, 1023);
  std::vector<cv::Point2d> cv_norm;
  cv::undistortPoints(px, cv_norm, c.K, c.dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-15));
  double worst_px = 0;
  for (size_t i = 0; i < px.size(); ++i) {
    const Point2 u = lens.undistort_pixel({px[i].x, px[i].y}, kConfig.undistort_max_iterations,
                                          kConfig.undistort_tolerance);
    CHECK(u.x == Approx(cv_norm[i].x).margin(1e-9));
    CHECK(u.y == Approx(cv_norm[i].y).margin(1e-9));
    const Point2 back = lens.project(u);
    worst_px = std::max(worst_px, std::hypot(back.x - px[i].x, back.y - px[i].y));
  }
  // The corners of a k1 = -0.195 lens included: far below a pixel's 1e-3.
  CHECK(worst_px < 1e-6);
}

TEST_CASE("a pixel's ray meets the marker plane where the field point was (parallax of its height)", "[field]") {
  const Rig4Camera0 c;
  const FieldCamera cam = camera0(100);
  for (const cv::Point3d X : {cv::Point3d(1500, 1700, 100), cv::Point3d(200, 300, 100), cv::Point3d(2900, 2900, 100)}) {
    const cv::Point2d px = project_cv(X, c);
    const Point2 u = cam.lens.undistort_pixel({px.x, px.y}, kConfig.undistort_max_iterations, kConfig.undistort_tolerance);
    Point3 on100, on0;
    REQUIRE(cam.placement.intersect_plane(u, 100, on100));
    CHECK(on100.x == Approx(X.x).margin(1e-6));
    CHECK(on100.y == Approx(X.y).margin(1e-6));
    // On the floor instead, the same ray lands further from the camera's
    // foot by height / (camera height - height) of the distance: parallax.
    REQUIRE(cam.placement.intersect_plane(u, 0, on0));
    const Point3 C = cam.placement.centre;
    const double scale = C.z / (C.z - 100);
    CHECK(on0.x - C.x == Approx((X.x - C.x) * scale).epsilon(1e-9));
    CHECK(on0.y - C.y == Approx((X.y - C.y) * scale).epsilon(1e-9));
  }
  // A plane above the camera is behind no ray that looks down.
  Point3 none;
  CHECK_FALSE(cam.placement.intersect_plane({0, 0}, cam.placement.centre.z + 10, none));
}

TEST_CASE("FieldCamera::map gives a robot's field position and heading from its image", "[field]") {
  const Rig4Camera0 c;
  const FieldCamera cam = camera0(100);
  const double radius_px = cam.expected_radius_px();
  double worst_heading = 0;
  for (double X = 300; X <= 2900; X += 650)
    for (double Y = 300; Y <= 2900; Y += 650)
      for (double heading : {0.0, 1.0, 2.5, -2.0, -M_PI / 2}) {
        // The image heading as the decoder measures it: the direction from
        // the ring's centre to the marker's nose in pixels.
        const cv::Point2d centre = project_cv({X, Y, 100}, c);
        if (centre.x < 30 || centre.y < 30 || centre.x > 994 || centre.y > 994) continue;
        const cv::Point2d nose = project_cv({X + 50 * std::cos(heading), Y + 50 * std::sin(heading), 100}, c);
        const double image_heading = std::atan2(nose.y - centre.y, nose.x - centre.x);
        const FieldPose f = cam.map({centre.x, centre.y}, image_heading, radius_px, kConfig);
        REQUIRE(f.valid);
        CHECK(f.x == Approx(X).margin(1e-6));
        CHECK(f.y == Approx(Y).margin(1e-6));
        worst_heading = std::max(worst_heading, std::abs(std::remainder(f.heading - heading, 2 * M_PI)));
      }
  // Only the lens' bend of the segment centre -> nose remains.
  CHECK(worst_heading < 0.1 * M_PI / 180);
  const FieldPose no_heading = cam.map({500, 500}, std::nan(""), radius_px, kConfig);
  CHECK(no_heading.valid);
  CHECK(std::isnan(no_heading.heading));
}

TEST_CASE("expected_radius_px is the ring OpenCV projects where the optical axis meets the plane", "[field]") {
  const Rig4Camera0 c;
  const FieldCamera cam = camera0(100);
  Point3 foot;
  REQUIRE(cam.placement.intersect_plane({0, 0}, 100, foot));
  const cv::Point2d centre = project_cv({foot.x, foot.y, 100}, c);
  double sum = 0;
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    const cv::Point2d rim = project_cv({foot.x + 50 * std::cos(a), foot.y + 50 * std::sin(a), 100}, c);
    sum += std::hypot(rim.x - centre.x, rim.y - centre.y);
  }
  CHECK(cam.expected_radius_px() == Approx(sum / 64).epsilon(1e-3));
  // About f R / depth: 817 px x 50 mm / ~3.1 m, the 13 px of the nominal marker.
  CHECK(cam.expected_radius_px() == Approx(13).margin(0.5));
}

TEST_CASE("fuse_sightings reports a robot seen by two cameras once, weighted by border margin", "[field]") {
  auto s = [](int cam, double x, double y, double h, int id, double w) {
    Sighting v;
    v.camera_index = cam;
    v.x = x;
    v.y = y;
    v.heading = h;
    v.id = id;
    v.confidence = 0.9;
    v.weight = w;
    return v;
  };
  SECTION("two cameras, 4 mm apart: one robot, the weighted mean") {
    const auto robots = fuse_sightings({s(0, 100, 0, 0.1, 5, 1.0), s(1, 104, 0, 0.3, 5, 1.0)}, 50, kConfig);
    REQUIRE(robots.size() == 1);
    CHECK(robots[0].x == Approx(102));
    CHECK(robots[0].heading == Approx(0.2));
    CHECK(robots[0].camera_mask == 3u);
    CHECK(robots[0].sightings == 2);
  }
  SECTION("a ring cut by its border (weight ~0) gives way to the other camera's") {
    const double w = sighting_weight(3, 13, 0.9, kConfig);  // 3 px from the border, R = 13
    CHECK(w == kConfig.min_weight);
    const auto robots = fuse_sightings({s(0, 100, 0, 0.1, 5, w), s(1, 110, 0, 0.3, 5, 0.9)}, 50, kConfig);
    REQUIRE(robots.size() == 1);
    CHECK(robots[0].x == Approx(110).margin(0.02));
    CHECK(robots[0].best == 1);
  }
  SECTION("headings across +-pi average to pi, not 0") {
    const auto robots = fuse_sightings({s(0, 0, 0, M_PI - 0.1, 5, 1), s(1, 1, 0, -M_PI + 0.1, 5, 1)}, 50, kConfig);
    REQUIRE(robots.size() == 1);
    CHECK(std::abs(std::remainder(robots[0].heading - M_PI, 2 * M_PI)) < 1e-9);
    CHECK(robots[0].heading > 0);
  }
  SECTION("two robots of one camera, or farther apart than half a marker radius, stay two") {
    CHECK(fuse_sightings({s(0, 0, 0, 0, 5, 1), s(0, 4, 0, 0, 6, 1)}, 50, kConfig).size() == 2);
    CHECK(fuse_sightings({s(0, 0, 0, 0, 5, 1), s(1, 30, 0, 0, 5, 1)}, 50, kConfig).size() == 2);
  }
  SECTION("one sighting per camera: the nearest of a camera's two joins") {
    const auto robots =
        fuse_sightings({s(0, 0, 0, 0, 5, 1), s(1, 10, 0, 0, 5, 0.5), s(1, 3, 0, 0, 5, 0.5)}, 50, kConfig);
    REQUIRE(robots.size() == 2);
    CHECK(robots[0].sightings == 2);
    CHECK(robots[0].x == Approx(1.0));  // (0 x 1 + 3 x 0.5) / 1.5
  }
  SECTION("the ID comes from the most confident sighting that has one") {
    Sighting a = s(0, 0, 0, 0, -1, 1), b = s(1, 1, 0, 0, 9, 0.5);
    const auto robots = fuse_sightings({a, b}, 50, kConfig);
    REQUIRE(robots.size() == 1);
    CHECK(robots[0].best == 0);
    CHECK(robots[0].id_source == 1);
  }
}
