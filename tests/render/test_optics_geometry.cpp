// The geometric imperfections of a real rig ("Real optics"): barrel
// distortion per camera tile, radius scale per camera, tilt. Each is checked
// against the formulas written out here and against what the
// rendered frame shows (frame_probe.hpp), not against the renderer's code.
#include <catch2/catch.hpp>

#include <cmath>

#include "frame_probe.hpp"
#include "marker_renderer.hpp"
#include "scene_truth.hpp"
#include "tile_lens.hpp"

using namespace mrt::render;
using mrt_test::clean_scene;
using mrt_test::kBandLimitingBlurPx;
using mrt_test::angle_diff;

namespace {

// The model for a tile of centre (cx, cy) and half-width h, inside
// the tile (rho <= sqrt 2).
void barrel(double cx, double cy, double h, double d, double x, double y, double& xd, double& yd) {
  const double ux = x - cx, uy = y - cy, rho2 = (ux * ux + uy * uy) / (h * h);
  xd = cx + ux * (1 - d * rho2);
  yd = cy + uy * (1 - d * rho2);
}

// The image of a ring (0.84 r .. r) at undistorted (x, y) through barrel():
// its area and centroid, integrated over the undistorted annulus with the
// formula's area element (1 - d rho^2)(1 - 3 d rho^2). Barrel distortion
// bends the ring a little, so its centroid lies slightly nearer the tile's
// centre than the image of the robot's centre (about 0.16 px for R = 13 in
// a 1024 px tile with d = 0.1).
struct RingImage {
  double area, x, y;
};
RingImage ring_through_barrel(double cx, double cy, double h, double d, double x, double y, double r) {
  RingImage out{0, 0, 0};
  const int nr = 64, na = 512;
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < na; ++j) {
      const double rr = r * (0.84 + 0.16 * (i + 0.5) / nr), a = 2 * M_PI * (j + 0.5) / na;
      const double px = x + rr * std::cos(a), py = y + rr * std::sin(a);
      const double rho2 = ((px - cx) * (px - cx) + (py - cy) * (py - cy)) / (h * h);
      const double da = rr * (0.16 * r / nr) * (2 * M_PI / na) * (1 - d * rho2) * (1 - 3 * d * rho2);
      double qx, qy;
      barrel(cx, cy, h, d, px, py, qx, qy);
      out.area += da;
      out.x += da * qx;
      out.y += da * qy;
    }
  out.x /= out.area;
  out.y /= out.area;
  return out;
}

}  // namespace

TEST_CASE("tiles: the 2x2 split of camera_gain, odd sizes included", "[render][optics]") {
  CameraTile t = camera_tile(1024, 768, 3);
  CHECK(t.x0 == 512);
  CHECK(t.y0 == 384);
  CHECK(t.x1 == 1024);
  CHECK(t.y1 == 768);
  t = camera_tile(1023, 7, 0);
  CHECK(t.x1 == 511);
  CHECK(t.y1 == 3);
  CHECK(camera_at(1024, 1024, 511.4, 100) == 0);
  CHECK(camera_at(1024, 1024, 511.6, 100) == 1);
  CHECK(camera_at(1024, 1024, 100, 600) == 2);
  CHECK(camera_at(1024, 1024, 600, 600) == 3);
}

TEST_CASE("lens: the issue's formula, its inverse, its Jacobian, the tangent beyond the corner",
          "[render][optics]") {
  // Camera 1 of a 1024 x 1024 frame: centre (767.5, 255.5), half-width 256.
  const CameraTile tile = camera_tile(1024, 1024, 1);
  const double cx = 767.5, cy = 255.5, h = 256;
  // d = 0.04: the midpoint of the tile's edge shows 4 % closer to the centre.
  double xd, yd;
  TileLens(tile, 0.04).distort(cx + h, cy, xd, yd);
  CHECK(xd == Approx(cx + 0.96 * h).epsilon(1e-12));
  CHECK(yd == Approx(cy));

  for (double d : {0.0, 0.02, 0.06, 0.10, 0.15}) {
    const TileLens lens(tile, d);
    for (double rho : {0.0, 0.3, 0.999, 1.2, 1.41, 1.5, 2.2, 3.0})
      for (double a : {0.3, 2.0, -2.4}) {
        INFO("d " << d << " rho " << rho << " angle " << a);
        const double x = cx + rho * h * std::cos(a), y = cy + rho * h * std::sin(a);
        lens.distort(x, y, xd, yd);
        if (rho <= std::sqrt(2.0)) {
          double ex, ey;
          barrel(cx, cy, h, d, x, y, ex, ey);
          CHECK(xd == Approx(ex).margin(1e-9));
          CHECK(yd == Approx(ey).margin(1e-9));
        }
        double xu, yu;
        lens.undistort(xd, yd, xu, yu);
        CHECK(xu == Approx(x).margin(1e-7));
        CHECK(yu == Approx(y).margin(1e-7));
        // Jacobian against central differences.
        double j[4], xp, yp, xm, ym;
        lens.jacobian(x, y, j);
        const double e = 1e-4;
        lens.distort(x + e, y, xp, yp);
        lens.distort(x - e, y, xm, ym);
        CHECK(j[0] == Approx((xp - xm) / (2 * e)).margin(1e-6));
        CHECK(j[2] == Approx((yp - ym) / (2 * e)).margin(1e-6));
        lens.distort(x, y + e, xp, yp);
        lens.distort(x, y - e, xm, ym);
        CHECK(j[1] == Approx((xp - xm) / (2 * e)).margin(1e-6));
        CHECK(j[3] == Approx((yp - ym) / (2 * e)).margin(1e-6));
        // min_scale bounds both local scales (singular values) nearby.
        const double tr = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
        const double det = j[0] * j[3] - j[1] * j[2];
        const double smallest = std::sqrt(0.5 * (tr - std::sqrt(tr * tr - 4 * det * det)));
        CHECK(lens.min_scale(x - 3, y + 2, 4) <= smallest + 1e-12);
      }
    // Continuous at the knee (rho = sqrt 2) and monotone beyond it.
    const double k = std::sqrt(2.0) * h, c = std::cos(0.7), s = std::sin(0.7);
    double x1, y1, x2, y2;
    lens.distort(cx + (k - 1e-6) * c, cy + (k - 1e-6) * s, x1, y1);
    lens.distort(cx + (k + 1e-6) * c, cy + (k + 1e-6) * s, x2, y2);
    CHECK(std::hypot(x2 - x1, y2 - y1) < 1e-5);
    lens.distort(cx + 2 * k * c, cy + 2 * k * s, x2, y2);
    CHECK(std::hypot(x2 - cx, y2 - cy) > std::hypot(x1 - cx, y1 - cy));
  }
  // No distortion gives the input back bit for bit.
  const TileLens none(tile, 0);
  none.distort(700.123456789, 3.3, xd, yd);
  CHECK(xd == 700.123456789);
  CHECK(yd == 3.3);
}

TEST_CASE("distortion: truth centre where the formula puts it, ring there at the apparent radius",
          "[render][optics]") {
  // The full-size arena frame: tiles of 1024, half-width h = 512, R = 13.
  const int W = 2048;
  const double R = 13, h = 512;
  SceneSpec s = clean_scene(W, W, kBandLimitingBlurPx);
  s.blur_sigma = 1.0;  // less spill of the ring into the pentagon's window on these small markers
  s.radius_px = R;
  const double d[4] = {0.10, 0.06, 0.0, 0.08};
  for (int k = 0; k < 4; ++k) s.distortion[k] = d[k];
  // One id-0 robot per camera, far out in its tile where the lens moves it most.
  s.robots = {{0, 120, 850, 0.4, MRT_COLOR_RED},
              {0, 2000, 110, -2.0, MRT_COLOR_RED},
              {0, 600, 1400, 2.9, MRT_COLOR_RED},
              {0, 1960, 1975, -0.9, MRT_COLOR_RED}};
  const RenderedFrame f = render_scene(s);
  const mrt::tools::Truth truth = truth_from_scene(s);
  const mrt_test::Demosaic img(f, s.bayer);
  for (int k = 0; k < 4; ++k) {
    INFO("camera " << k << ", d " << d[k]);
    const RobotSpec& rb = s.robots[k];
    const double cx = (k & 1) ? 1535.5 : 511.5, cy = (k & 2) ? 1535.5 : 511.5;
    double ex, ey;
    barrel(cx, cy, h, d[k], rb.x, rb.y, ex, ey);
    // Apparent radius: geometric mean of the tangential (1 - d rho^2) and
    // radial (1 - 3 d rho^2) scales.
    const double rho2 = ((rb.x - cx) * (rb.x - cx) + (rb.y - cy) * (rb.y - cy)) / (h * h);
    const double radius = R * std::sqrt((1 - d[k] * rho2) * (1 - 3 * d[k] * rho2));
    // Heading: the forward axis through the formula, by differences.
    double fx, fy;
    barrel(cx, cy, h, d[k], rb.x + 1e-3 * std::cos(rb.heading), rb.y + 1e-3 * std::sin(rb.heading), fx, fy);
    const double heading = std::atan2(fy - ey, fx - ex);

    const auto& t = truth.robots[k];
    CHECK(t.x == Approx(ex).margin(1e-4));
    CHECK(t.y == Approx(ey).margin(1e-4));
    CHECK(angle_diff(t.heading, heading) == Approx(0).margin(1e-5));
    REQUIRE(t.radius.has_value());
    CHECK(*t.radius == Approx(radius).margin(1e-4));

    const mrt_test::Moments ring = mrt_test::ring_moments(img, ex, ey, R + 10);
    const RingImage want = ring_through_barrel(cx, cy, h, d[k], rb.x, rb.y, R);
    WARN("camera " << k << ": ring centroid (" << ring.x - ex << ", " << ring.y - ey << ") from the truth, ("
                   << want.x - ex << ", " << want.y - ey << ") by the formula; radius "
                   << mrt_test::ring_radius(ring) << " for " << radius);
    CHECK(std::hypot(ring.x - ex, ring.y - ey) < 0.3);
    CHECK(std::hypot(ring.x - want.x, ring.y - want.y) < 0.05);
    CHECK(ring.mass == Approx(want.area).epsilon(0.005));
    CHECK(mrt_test::ring_radius(ring) == Approx(radius).epsilon(0.01));
    CHECK(std::fabs(angle_diff(mrt_test::pentagon_direction(img, ring, radius), heading)) < 3 * M_PI / 180);
  }
  CHECK(truth.radius_px == R);  // the nominal R a user types
}

TEST_CASE("distortion: each tile shows a little more than its quadrant", "[render][optics]") {
  // A red disc just right of camera 0's quadrant: camera 0's strong barrel
  // lens reaches past the seam and shows it too, at its right edge.
  SceneSpec s = clean_scene(512, 512, kBandLimitingBlurPx);
  s.blur_sigma = 0;
  s.distortion[0] = 0.1;
  Distractor disc;
  disc.x = 262;
  disc.y = 128;
  disc.a = 4;
  s.distractors = {disc};
  const RenderedFrame f = render_scene(s);
  const mrt_test::Demosaic img(f, s.bayer);
  auto redness = [&](int x, int y) { return img.at(x, y, 0) - img.at(x, y, 1); };
  CHECK(redness(262, 128) > 150);  // camera 1, no lens: where it is
  // Camera 0's edge column 255 shows scene x = 127.5 + 128 * rho with
  // rho (1 - 0.1 rho^2) = 1, rho = 1.1535: about 275 at the edge midpoint;
  // the disc (258..266) lies between the seam and that.
  int red_in_camera0 = 0;
  for (int y = 120; y < 137; ++y)
    for (int x = 240; x < 256; ++x) red_in_camera0 += redness(x, y) > 90;
  CHECK(red_in_camera0 > 4);
}

TEST_CASE("radius scale: camera k draws markers at R s_k; truth keeps R and gives R s_k per robot",
          "[render][optics]") {
  const double R = 16, scale[4] = {0.8, 1.0, 1.25, 1.1};
  SceneSpec s = clean_scene(512, 512, kBandLimitingBlurPx);
  s.radius_px = R;
  for (int k = 0; k < 4; ++k) s.radius_scale[k] = scale[k];
  s.robots = {{0, 128, 128, 1.0, MRT_COLOR_RED},
              {0, 384, 128, -1.0, MRT_COLOR_RED},
              {0, 128, 384, 3.0, MRT_COLOR_RED},
              {0, 384, 384, -2.5, MRT_COLOR_RED}};
  const mrt_test::Demosaic img(render_scene(s), s.bayer);
  const mrt::tools::Truth truth = truth_from_scene(s);
  CHECK(truth.radius_px == R);
  for (int k = 0; k < 4; ++k) {
    INFO("camera " << k);
    const RobotSpec& rb = s.robots[k];
    const mrt_test::Moments ring = mrt_test::ring_moments(img, rb.x, rb.y, R * scale[k] + 10);
    CHECK(mrt_test::ring_radius(ring) == Approx(R * scale[k]).epsilon(0.02));
    CHECK(std::hypot(ring.x - rb.x, ring.y - rb.y) < 0.1);
    CHECK(truth.robots[k].x == rb.x);  // nothing moves it
    CHECK(truth.robots[k].heading == rb.heading);
    REQUIRE(truth.robots[k].radius.has_value());
    CHECK(*truth.robots[k].radius == Approx(R * scale[k]));
  }
  // Without radius scales or lenses the truth has no per-robot radius.
  s.radius_scale[0] = s.radius_scale[2] = s.radius_scale[3] = 1;
  for (const auto& r : truth_from_scene(s).robots) CHECK_FALSE(r.radius.has_value());
}

TEST_CASE("tilt: rings become ellipses of axis ratio cos(tilt) along each camera's direction",
          "[render][optics]") {
  const double R = 20, tilt = 30, dir[4] = {0.0, 0.7, -1.2, 2.0};
  SceneSpec s = clean_scene(512, 512, kBandLimitingBlurPx);
  s.radius_px = R;
  s.tilt_deg = tilt;
  for (int k = 0; k < 4; ++k) s.tilt_direction[k] = dir[k];
  s.robots = {{0, 128, 128, 0.5, MRT_COLOR_RED},
              {0, 384, 128, 2.0, MRT_COLOR_RED},
              {0, 128, 384, -0.4, MRT_COLOR_RED},
              {0, 384, 384, -2.9, MRT_COLOR_RED}};
  const mrt_test::Demosaic img(render_scene(s), s.bayer);
  const mrt::tools::Truth truth = truth_from_scene(s);
  const double c = std::cos(tilt * M_PI / 180);
  for (int k = 0; k < 4; ++k) {
    INFO("camera " << k);
    const RobotSpec& rb = s.robots[k];
    // The squashed forward axis: f - (1 - c) (f . n) n.
    const double fx = std::cos(rb.heading), fy = std::sin(rb.heading), nx = std::cos(dir[k]), ny = std::sin(dir[k]);
    const double along = (1 - c) * (fx * nx + fy * ny);
    const double heading = std::atan2(fy - along * ny, fx - along * nx);
    CHECK(truth.robots[k].x == rb.x);  // the centre stays
    CHECK(truth.robots[k].y == rb.y);
    CHECK(angle_diff(truth.robots[k].heading, heading) == Approx(0).margin(1e-6));
    CHECK_FALSE(truth.robots[k].radius.has_value());

    const mrt_test::Moments ring = mrt_test::ring_moments(img, rb.x, rb.y, R + 10);
    double a, b;
    mrt_test::ring_axes(ring, a, b);
    WARN("camera " << k << ": axes " << a << " x " << b << ", ratio " << b / a << " for " << c);
    CHECK(b / a == Approx(c).margin(0.01));
    CHECK(a == Approx(R).epsilon(0.02));
    CHECK(std::fabs(std::remainder(ring.minor_axis_angle() - dir[k], M_PI)) < 2 * M_PI / 180);
    CHECK(std::fabs(angle_diff(mrt_test::pentagon_direction(img, ring, R), heading)) < 2.5 * M_PI / 180);
  }
}

TEST_CASE("layout with distortion: no marker shows in two tiles or is cut by a seam",
          "[render][optics][layout]") {
  for (uint64_t seed : {1, 4000, 90001}) {
    INFO("seed " << seed);
    LayoutSpec L;
    L.width = L.height = 1024;
    L.robots = 40;
    L.distractors = 0;  // red too: they would count as ring
    L.seed = seed;
    for (int k = 0; k < 4; ++k) {
      L.distortion[k] = 0.1;
      L.radius_scale[k] = 1.1;
    }
    L.motion_blur_px = 6;
    SceneSpec s = random_scene(L);
    REQUIRE(s.robots.size() == 40);
    s.noise_sigma = 0;
    s.blur_sigma = 2.0;
    s.floor_texture = 0;
    s.light_gradient = 0;
    const double R = L.radius_px * 1.1;
    // Undistorted, every centre keeps 2R plus at least the neighbouring
    // lens's displacement at the seam (d h) from both seams.
    for (const RobotSpec& r : s.robots) {
      CHECK(std::fabs(r.x - 511.5) >= 2 * R + 0.1 * 256);
      CHECK(std::fabs(r.y - 511.5) >= 2 * R + 0.1 * 256);
    }
    // All red in the frame is whole rings: a ring cut by a seam would miss
    // some, a marker seen twice would add some elsewhere.
    const mrt_test::Demosaic img(render_scene(s), s.bayer);
    const mrt::tools::Truth truth = truth_from_scene(s);
    std::vector<RingImage> want;
    double rings = 0;
    for (const RobotSpec& r : s.robots) {
      const double cx = r.x < 511.5 ? 255.5 : 767.5, cy = r.y < 511.5 ? 255.5 : 767.5;
      want.push_back(ring_through_barrel(cx, cy, 256, 0.1, r.x, r.y, R));
      rings += want.back().area;
    }
    // The measure scatters by about 0.3 % a ring; a fifth of one ring is 0.5 %.
    CHECK(mrt_test::ring_moments(img, 512, 512, 1e4).mass == Approx(rings).epsilon(0.004));
    // And each lone robot's ring is whole where the truth puts it.
    for (size_t i = 0; i < truth.robots.size(); ++i) {
      const auto& t = truth.robots[i];
      const double window = *t.radius + 3 + 8;  // the radius, half the motion, 4 sigma of blur
      bool alone = true;
      for (const auto& o : truth.robots)
        alone = alone && (&o == &t || std::hypot(o.x - t.x, o.y - t.y) > window + *o.radius + 11);
      if (!alone) continue;
      INFO("robot at " << t.x << ", " << t.y);
      CHECK(mrt_test::ring_moments(img, t.x, t.y, window).mass == Approx(want[i].area).epsilon(0.012));
    }
  }
}
