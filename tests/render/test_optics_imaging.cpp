// The photometric and per-robot imperfections of a real rig ("Real
// optics"): motion blur, cables, glints, defocus, exposure, white balance,
// read noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "frame_probe.hpp"
#include "marker_renderer.hpp"
#include "scene_truth.hpp"

using namespace mrt::render;
using mrt_test::clean_scene;
using mrt_test::kBandLimitingBlurPx;

namespace {

// A flat colour over the whole frame.
Distractor flat(uint8_t r, uint8_t g, uint8_t b) {
  Distractor d;
  d.kind = Distractor::Rect;
  d.x = d.y = 0;
  d.a = d.b = 1e5;
  d.r = r, d.g = g, d.b_ = b;
  return d;
}

int level(const RenderedFrame& f, int x, int y) { return f.mosaic[static_cast<size_t>(y) * f.width + x]; }

// The scene with its robots at rest at mid-exposure.
SceneSpec still_at_mid(SceneSpec s) {
  for (RobotSpec& r : s.robots) r.motion_x = r.motion_y = 0;
  return s;
}

}  // namespace

TEST_CASE("motion blur: truth at mid-exposure, the frame the mean of the marker along its travel",
          "[render][optics]") {
  const double R = 16;
  for (double dir : {0.0, 0.9, -2.2})
    for (double travel : {6.0, 10.5}) {
      INFO("travel " << travel << " along " << dir);
      SceneSpec s = clean_scene(160, 160, kBandLimitingBlurPx);
      s.radius_px = R;
      RobotSpec rb{0, 80.3, 79.6, 1.0, MRT_COLOR_RED};
      const double mx = travel * std::cos(dir), my = travel * std::sin(dir);
      rb.motion_x = mx;
      rb.motion_y = my;
      s.robots = {rb};
      const mrt::tools::Truth truth = truth_from_scene(s);
      CHECK(truth.robots[0].x == rb.x);
      CHECK(truth.robots[0].y == rb.y);
      const RenderedFrame moving = render_scene(s);
      // T = ceil(L) + 1 still markers evenly spaced from -L/2 to +L/2 over
      // the floor, averaged: the whole exposure (blur and gains are linear).
      const int T = static_cast<int>(std::ceil(travel)) + 1;
      std::vector<double> mean(moving.mosaic.size(), 0.0);
      for (int i = 0; i < T; ++i) {
        SceneSpec still = s;
        still.robots[0].motion_x = still.robots[0].motion_y = 0;
        still.robots[0].x += (i / (T - 1.0) - 0.5) * mx;
        still.robots[0].y += (i / (T - 1.0) - 0.5) * my;
        const RenderedFrame f = render_scene(still);
        for (size_t p = 0; p < mean.size(); ++p) mean[p] += f.mosaic[p] / double(T);
      }
      double worst = 0;
      for (size_t p = 0; p < mean.size(); ++p) worst = std::max(worst, std::fabs(moving.mosaic[p] - mean[p]));
      CHECK(worst <= 1.0);  // both rounded to 8 bits
      // The smear's centre is the mid-exposure position; it spreads by the
      // positions' variance, L^2 (T + 1) / (12 (T - 1)), along the motion.
      const mrt_test::Demosaic img(moving, s.bayer);
      const mrt_test::Moments ring = mrt_test::ring_moments(img, rb.x, rb.y, R + travel / 2 + 10);
      const mrt_test::Demosaic still_img(render_scene(still_at_mid(s)), s.bayer);
      const mrt_test::Moments mid = mrt_test::ring_moments(still_img, rb.x, rb.y, R + 10);
      CHECK(std::hypot(ring.x - rb.x, ring.y - rb.y) < 0.1);
      const double c = std::cos(dir), sn = std::sin(dir);
      const double dxx = ring.xx - mid.xx, dxy = ring.xy - mid.xy, dyy = ring.yy - mid.yy;
      const double along = dxx * c * c + 2 * dxy * c * sn + dyy * sn * sn;
      const double across = dxx * sn * sn - 2 * dxy * c * sn + dyy * c * c;
      CHECK(along == Approx(travel * travel * (T + 1) / (12.0 * (T - 1))).epsilon(0.03));
      CHECK(across == Approx(0).margin(0.3));  // the demosaic's residue of the inner parts
    }
}

TEST_CASE("motion blur in the layout: an exact share moves, up to L, the same robots as the share grows",
          "[render][optics][layout]") {
  LayoutSpec L;
  L.width = L.height = 1024;
  L.robots = 40;
  L.motion_blur_px = 8;
  L.motion_fraction = 0.25;
  const SceneSpec quarter = random_scene(L);
  L.motion_fraction = 0.5;
  const SceneSpec half = random_scene(L);
  int moving = 0;
  for (size_t i = 0; i < half.robots.size(); ++i) {
    const double q = std::hypot(quarter.robots[i].motion_x, quarter.robots[i].motion_y);
    const double h = std::hypot(half.robots[i].motion_x, half.robots[i].motion_y);
    CHECK(h <= 8);
    moving += h > 0;
    if (q > 0) CHECK(half.robots[i].motion_x == quarter.robots[i].motion_x);
    CHECK(half.robots[i].x == quarter.robots[i].x);  // the rest of the scene stays
  }
  CHECK(moving == 20);
}

TEST_CASE("cables: dark along their line over the marker, nothing changed beyond the soft edge",
          "[render][optics]") {
  const double R = 16;
  SceneSpec s = clean_scene(128, 128, kBandLimitingBlurPx);
  s.blur_sigma = 0;
  s.radius_px = R;
  s.robots = {{0, 64, 64, 0.4, MRT_COLOR_RED}};
  const RenderedFrame plain = render_scene(s);
  Cable c;
  c.x = 66;
  c.y = 62;
  c.angle = 2.0;
  c.half_length = 6 * R / 2;
  c.width = 3;
  s.cables = {c};
  const RenderedFrame cabled = render_scene(s);
  const double ca = std::cos(c.angle), sa = std::sin(c.angle);
  int core = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const double along = (x - c.x) * ca + (y - c.y) * sa, across = std::fabs(-(x - c.x) * sa + (y - c.y) * ca);
      if (std::fabs(along) > c.half_length) continue;
      INFO("pixel " << x << ", " << y << ", " << across << " px off the line");
      if (across > c.width / 2 + 1.01) CHECK(level(cabled, x, y) == level(plain, x, y));
      if (across < c.width / 2 - 1) {  // the opaque core: sRGB (30, 30, 32)
        ++core;
        CHECK(std::abs(level(cabled, x, y) - (bayer_channel(s.bayer, x, y) == 2 ? 32 : 30)) <= 1);
      }
    }
  CHECK(core > 40);  // the core crosses the whole marker: 6R of one-pixel-wide strip

  // In the layout: an exact share, each crossing its marker near the centre.
  LayoutSpec L;
  L.width = L.height = 1024;
  L.robots = 30;
  L.cable_fraction = 0.3;
  L.cable_width_px = 4;
  const SceneSpec scene = random_scene(L);
  REQUIRE(scene.cables.size() == 9);
  for (const Cable& k : scene.cables) {
    double nearest = 1e9;  // the line runs through (k.x, k.y)
    for (const RobotSpec& r : scene.robots) nearest = std::min(nearest, std::hypot(r.x - k.x, r.y - k.y));
    CHECK(nearest <= 0.5 * L.radius_px);
    CHECK(k.half_length == Approx(3 * L.radius_px));
    CHECK(k.width == 4);
  }
}

TEST_CASE("glints: a bright spot that saturates all three channels, even defocused", "[render][optics]") {
  const double R = 16;
  for (double blur : {0.7, 1.6}) {
    SceneSpec s = clean_scene(128, 128, kBandLimitingBlurPx);
    s.blur_sigma = blur;
    s.radius_px = R;
    s.robots = {{0, 64, 64, 0.0, MRT_COLOR_RED}};
    // On the white gap behind the pentagon, and on the red ring: +200 takes
    // white past 255 in every channel, the ring in red.
    Glint on_disc, on_ring;
    on_disc.x = 64 - 0.08 * R;
    on_disc.y = 64.3;
    on_disc.sigma = 1.0;
    on_ring.x = 64;
    on_ring.y = 64 + 0.92 * R;
    on_ring.sigma = 2.0;
    s.glints = {on_disc, on_ring};
    const RenderedFrame f = render_scene(s);
    for (const Glint& g : s.glints) {
      INFO("blur " << blur << ", glint at " << g.x << ", " << g.y);
      std::set<int> saturated;  // channels seen at 255 in the 2 x 2 cell at the spot
      for (int y = static_cast<int>(g.y); y <= static_cast<int>(g.y) + 1; ++y)
        for (int x = static_cast<int>(g.x); x <= static_cast<int>(g.x) + 1; ++x)
          if (level(f, x, y) == 255) saturated.insert(bayer_channel(s.bayer, x, y));
      CHECK(saturated.count(0) == 1);
      if (&g == &s.glints[0]) CHECK(saturated.size() == 3);
    }
    // Away from the spots the marker is as it was.
    SceneSpec none = s;
    none.glints.clear();
    CHECK(level(f, 64 + 10, 64 - 12) == level(render_scene(none), 64 + 10, 64 - 12));
  }

  LayoutSpec L;
  L.width = L.height = 1024;
  L.robots = 30;
  L.glint_fraction = 0.3;
  const SceneSpec scene = random_scene(L);
  REQUIRE(scene.glints.size() == 9);
  for (const Glint& g : scene.glints) {
    double nearest = 1e9;
    for (const RobotSpec& r : scene.robots) nearest = std::min(nearest, std::hypot(r.x - g.x, r.y - g.y));
    CHECK(nearest <= 0.9 * L.radius_px);
    CHECK(g.sigma >= 1);
    CHECK(g.sigma <= 2);
    CHECK(g.level == 200);
  }
}

TEST_CASE("exposure and white balance: gains per camera and channel, before the clip",
          "[render][optics]") {
  SceneSpec s = clean_scene(16, 16, kBandLimitingBlurPx);
  s.blur_sigma = 0;
  s.distractors = {flat(100, 60, 30)};
  const double exposure[4] = {1.5, 0.4, 1.0, 2.0};
  const double wb[4][3] = {{1.2, 1.0, 0.8}, {0.7, 1.3, 1.0}, {1.0, 1.0, 1.0}, {1.1, 0.9, 1.25}};
  for (int k = 0; k < 4; ++k) {
    s.exposure[k] = exposure[k];
    for (int c = 0; c < 3; ++c) s.white_balance[k][c] = wb[k][c];
  }
  s.camera_gain[2] = 0.5;
  const RenderedFrame f = render_scene(s);
  const double colour[3] = {100, 60, 30};
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const int k = (y >= 8) * 2 + (x >= 8), c = bayer_channel(s.bayer, x, y);
      const double v = colour[c] * exposure[k] * wb[k][c] * (k == 2 ? 0.5 : 1.0);
      INFO("pixel " << x << ", " << y);
      CHECK(level(f, x, y) == std::min(255L, std::lround(v)));
    }
}

TEST_CASE("exposure 2 clips the white disc to 255, 0.4 dims it", "[render][optics]") {
  const double R = 16;
  SceneSpec s = clean_scene(256, 256, kBandLimitingBlurPx);
  s.blur_sigma = 0.7;
  s.radius_px = R;
  s.light_gradient = 0.15;  // the default lighting does not save the disc from clipping
  s.exposure[0] = 2.0;
  s.exposure[3] = 0.4;
  s.robots = {{0, 64, 64, 0.3, MRT_COLOR_RED}, {0, 192, 192, -1.3, MRT_COLOR_RED}};
  const RenderedFrame f = render_scene(s);
  int clipped = 0, dim = 0, probes = 0;
  for (const RobotSpec& r : s.robots)
    for (int y = static_cast<int>(r.y - R); y <= static_cast<int>(r.y + R); ++y)
      for (int x = static_cast<int>(r.x - R); x <= static_cast<int>(r.x + R); ++x) {
        double u, v;
        image_to_marker(r.x, r.y, r.heading, R, x, y, u, v);
        if (marker_part_at(u, v, r.id) != MarkerPart::Disc || !marker_point_is_deep(u, v, r.id, 3.0 / R)) continue;
        ++probes;
        if (r.x < 128) clipped += level(f, x, y) == 255;
        else dim += std::abs(level(f, x, y) - 235 * 0.4) <= 0.15 * 235 * 0.4 + 1;
      }
  CHECK(probes > 100);
  CHECK(clipped + dim == probes);
}

TEST_CASE("defocus up to 2.5 px and read noise up to 10 levels work as specified", "[render][optics]") {
  // A vertical step, a rect from x = 64.25 on: its pixels are 0, 1/4 (the
  // four samples across pixel 64) and 1 of the way from floor to rect, and
  // each row must be that blurred by a Gaussian of sigma, to the rounding.
  for (double sigma : {1.0, 1.6, 2.5}) {
    SceneSpec s = clean_scene(128, 8, kBandLimitingBlurPx);
    s.blur_sigma = sigma;
    s.floor_level = 50;
    Distractor d = flat(200, 200, 200);
    d.x = 64.25 + 1e5;
    s.distractors = {d};
    const RenderedFrame f = render_scene(s);
    const int reach = static_cast<int>(std::ceil(4 * sigma));
    std::vector<double> kernel;
    double total = 0;
    for (int k = -reach; k <= reach; ++k) total += kernel.emplace_back(std::exp(-0.5 * k * k / (sigma * sigma)));
    for (int x = 40; x < 88; ++x) {
      double want = 0;
      for (int k = -reach; k <= reach; ++k)
        want += kernel[k + reach] / total * (x - k >= 65 ? 200 : x - k == 64 ? 50 + 150 * 0.25 : 50);
      INFO("sigma " << sigma << ", x " << x);
      for (int y = 0; y < 8; ++y) CHECK(std::fabs(level(f, x, y) - want) <= 0.6);
    }
  }
  SceneSpec s = clean_scene(256, 256, kBandLimitingBlurPx);
  s.blur_sigma = 0;
  s.noise_sigma = 10;
  s.distractors = {flat(128, 128, 128)};
  const RenderedFrame f = render_scene(s);
  double sum = 0, sum2 = 0;
  for (uint8_t v : f.mosaic) {
    sum += v;
    sum2 += double(v) * v;
  }
  const double n = f.mosaic.size(), mean = sum / n;
  CHECK(mean == Approx(128).margin(0.1));
  CHECK(std::sqrt(sum2 / n - mean * mean) == Approx(std::sqrt(100 + 1.0 / 12)).epsilon(0.02));
}
