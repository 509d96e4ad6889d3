// fit_ring's first narrow pass is kept when the ring needs the wide search
// and reused by that search: the reuse must give the fit a fresh search
// gives, and must not happen on other pixels at the same crop coordinates.
#include <catch2/catch.hpp>

#include <cmath>

#include "decode/mosaic_source.hpp"
#include "decode/ring_locator.hpp"
#include "decode/ringness_image.hpp"
#include "test_support.hpp"

using namespace mrt::decode;

namespace {

// A crop as decode_pose makes it: even origin, the ring's reach around the
// start.
struct Crop {
  int x0 = 0, y0 = 0;
  Image raw, ringness;
  Rect valid;
  double sx = 0, sy = 0;  // the start, crop px
};

Crop crop_from(const MosaicSource& src, int x0, int y0, int size, double sx, double sy) {
  Crop c;
  c.x0 = x0;
  c.y0 = y0;
  src.copy_crop(x0, y0, size, size, c.raw);
  c.valid = Rect(-x0, -y0, src.width(), src.height()) & Rect(1, 1, size - 2, size - 2);
  c.sx = sx;
  c.sy = sy;
  return c;
}

int crop_size(const RadiusRange& radii) { return 2 * (static_cast<int>(std::ceil(1.85 * radii.max)) + 3) + 2; }

Crop crop_at(const MosaicSource& src, double x, double y, const RadiusRange& radii) {
  const int half = crop_size(radii) / 2 - 1;
  const int x0 = static_cast<int>(std::floor(x - half)) & ~1, y0 = static_cast<int>(std::floor(y - half)) & ~1;
  return crop_from(src, x0, y0, crop_size(radii), x - x0, y - y0);
}

void require_same_fit(const RingFit& a, const RingFit& b) {
  REQUIRE(a.ok == b.ok);
  CHECK(a.frame.cx == b.frame.cx);
  CHECK(a.frame.cy == b.frame.cy);
  CHECK(a.radius == b.radius);
  CHECK(a.level == b.level);
  CHECK(a.residual == b.residual);
  CHECK(a.rays_good == b.rays_good);
  CHECK(a.broken_rays == b.broken_rays);
}

}  // namespace

TEST_CASE("ring locator: the wide search reuses the first pass only on the pixels it read", "[decode][ring]") {
  const auto frames = mrt_test::load_set("small16");
  REQUIRE(!frames.empty());
  const mrt_test::Frame& f = frames[0];
  REQUIRE(f.robots.size() >= 2);
  const MosaicSource src(f.pixels.data(), f.width, f.height, f.width);
  // The wide search takes over from a start 0.35 R off; from the centre,
  // with the ring 15 % larger than expected, the kept pass itself is where
  // the narrow passes start.
  struct Case {
    double offset_r, nominal_share;
  };
  for (const Case& k : {Case{0.35, 1.0}, Case{0.0, 0.87}}) {
    RadiusRange radii;
    radii.nominal = k.nominal_share * f.radius;
    radii.min = 0.75 * f.radius;
    radii.max = 1.25 * f.radius;
    int kept = 0;
    for (size_t i = 0; i + 1 < f.robots.size(); ++i) {
      const auto& robot = f.robots[i];
      Crop c = crop_at(src, robot.x + k.offset_r * f.radius, robot.y, radii);
      const Rect near = near_ring_box(c.sx, c.sy, radii);
      ringness_from_mosaic(c.raw, f.bayer, 0, c.ringness, &near);
      if (!fit_ring(c.ringness, c.valid & near, radii, c.sx, c.sy, false).needs_wide) continue;
      ++kept;
      ringness_from_mosaic(c.raw, f.bayer, 0, c.ringness);
      const RingFit from_memo = fit_ring(c.ringness, c.valid, radii, c.sx, c.sy, true);
      // The memo is spent: this search starts afresh.
      const RingFit fresh = fit_ring(c.ringness, c.valid, radii, c.sx, c.sy, true);
      INFO("offset " << k.offset_r << " R, nominal " << k.nominal_share << " R, robot " << i);
      require_same_fit(from_memo, fresh);

      // Another robot's crop, the start at the same crop coordinates, after
      // a kept pass: its pixels differ, so its search must not take it.
      const auto& other = f.robots[i + 1];
      const int shift_x = 2 * static_cast<int>(std::lround((other.x - robot.x) / 2));
      const int shift_y = 2 * static_cast<int>(std::lround((other.y - robot.y) / 2));
      Crop d = crop_from(src, c.x0 + shift_x, c.y0 + shift_y, c.raw.cols, c.sx, c.sy);
      ringness_from_mosaic(c.raw, f.bayer, 0, c.ringness, &near);
      REQUIRE(fit_ring(c.ringness, c.valid & near, radii, c.sx, c.sy, false).needs_wide);
      ringness_from_mosaic(d.raw, f.bayer, 0, d.ringness);
      const RingFit other_after_keep = fit_ring(d.ringness, d.valid, radii, d.sx, d.sy, true);
      const RingFit other_fresh = fit_ring(d.ringness, d.valid, radii, d.sx, d.sy, true);
      require_same_fit(other_after_keep, other_fresh);
    }
    INFO("offset " << k.offset_r << " R, nominal " << k.nominal_share << " R");
    CHECK(kept > 0);
  }
}
