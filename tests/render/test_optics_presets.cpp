// The optics presets and the rig they draw (optics_spec.hpp): values as
// documented, ideal = the defaults, determinism and speed of harsh frames.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "marker_renderer.hpp"
#include "optics_spec.hpp"
#include "scene_truth.hpp"

using namespace mrt::render;

namespace {

// A frame's scene with every optics option through apply_optics, as
// mrt-render builds it.
SceneSpec optics_scene(const OpticsSpec& o, LayoutSpec L, uint64_t rig_seed) {
  SceneSpec imaging;
  apply_optics(o, rig_seed, L, imaging);
  SceneSpec s = random_scene(L);
  copy_imaging(imaging, s);
  return s;
}

OpticsSpec preset(const char* name) {
  OpticsSpec o;
  REQUIRE(apply_optics_preset(name, o));
  return o;
}

}  // namespace

TEST_CASE("presets set what they say; ideal is the defaults", "[render][optics]") {
  OpticsSpec o = preset("moderate");
  for (int k = 0; k < 4; ++k) {
    INFO("camera " << k);
    CHECK(o.distortion.lo[k] == 0.06);
    CHECK(o.distortion.hi[k] == 0.06);
    CHECK(o.radius_scale.lo[k] == 0.95);
    CHECK(o.radius_scale.hi[k] == 1.05);
    CHECK(o.exposure.lo[k] == 0.7);
    CHECK(o.exposure.hi[k] == 1.4);
    for (const CameraRange& c : o.white_balance) {
      CHECK(c.lo[k] == 0.9);
      CHECK(c.hi[k] == 1.1);
    }
  }
  CHECK(o.tilt_deg == 10);
  CHECK(o.blur_sigma == 1.0);
  CHECK(o.motion_blur_px == 4);
  CHECK(o.motion_fraction == 1);
  CHECK(o.cable_fraction == 0.1);
  CHECK(o.cable_width_px == 2);
  CHECK(o.glint_fraction == 0.1);
  CHECK(o.noise_sigma == 4);

  o = preset("harsh");
  for (int k = 0; k < 4; ++k) {
    INFO("camera " << k);
    CHECK(o.distortion.lo[k] == 0.10);
    CHECK(o.distortion.hi[k] == 0.10);
    CHECK(o.radius_scale.lo[k] == 0.9);
    CHECK(o.radius_scale.hi[k] == 1.1);
    CHECK(o.exposure.lo[k] == 0.5);
    CHECK(o.exposure.hi[k] == 1.8);
    for (const CameraRange& c : o.white_balance) {
      CHECK(c.lo[k] == 0.7);
      CHECK(c.hi[k] == 1.3);
    }
  }
  CHECK(o.tilt_deg == 20);
  CHECK(o.blur_sigma == 1.6);
  CHECK(o.motion_blur_px == 8);
  CHECK(o.motion_fraction == 1);
  CHECK(o.cable_fraction == 0.3);
  CHECK(o.cable_width_px == 4);
  CHECK(o.glint_fraction == 0.3);
  CHECK(o.noise_sigma == 8);

  CHECK_FALSE(apply_optics_preset("wobbly", o));
  CHECK(o.noise_sigma == 8);  // untouched

  o = preset("ideal");
  const OpticsSpec defaults;
  for (int k = 0; k < 4; ++k) {
    CHECK(o.distortion.hi[k] == defaults.distortion.hi[k]);
    CHECK(o.radius_scale.lo[k] == defaults.radius_scale.lo[k]);
    CHECK(o.exposure.hi[k] == defaults.exposure.hi[k]);
  }
  CHECK(o.tilt_deg == defaults.tilt_deg);
  CHECK(o.blur_sigma == SceneSpec{}.blur_sigma);
  CHECK(o.noise_sigma == SceneSpec{}.noise_sigma);
  CHECK(o.motion_blur_px == 0);
  CHECK(o.cable_fraction == 0);
  CHECK(o.glint_fraction == 0);
}

TEST_CASE("the rig a preset draws: in its ranges, per camera, the same for the same seed",
          "[render][optics]") {
  LayoutSpec L, L2, L3;
  SceneSpec a, b, c;
  apply_optics(preset("harsh"), 7, L, a);
  apply_optics(preset("harsh"), 7, L2, b);
  apply_optics(preset("harsh"), 8, L3, c);
  std::set<double> scales;
  for (int k = 0; k < 4; ++k) {
    INFO("camera " << k);
    CHECK(a.distortion[k] == 0.10);
    CHECK(L.distortion[k] == 0.10);
    CHECK(L.radius_scale[k] == a.radius_scale[k]);
    CHECK(a.radius_scale[k] >= 0.9);
    CHECK(a.radius_scale[k] <= 1.1);
    CHECK(a.exposure[k] >= 0.5);
    CHECK(a.exposure[k] <= 1.8);
    for (int ch = 0; ch < 3; ++ch) {
      CHECK(a.white_balance[k][ch] >= 0.7);
      CHECK(a.white_balance[k][ch] <= 1.3);
      CHECK(a.white_balance[k][ch] == b.white_balance[k][ch]);
    }
    CHECK(a.radius_scale[k] == b.radius_scale[k]);
    CHECK(a.exposure[k] == b.exposure[k]);
    CHECK(a.tilt_direction[k] == b.tilt_direction[k]);
    scales.insert(a.radius_scale[k]);
  }
  CHECK(scales.size() == 4);  // each camera its own
  CHECK(a.radius_scale[0] != c.radius_scale[0]);
  CHECK(a.tilt_deg == 20);
  CHECK(a.blur_sigma == 1.6);
  CHECK(a.noise_sigma == 8);
  CHECK(L.motion_blur_px == 8);
  CHECK(L.motion_fraction == 1);
  CHECK(L.cable_fraction == 0.3);
  CHECK(L.cable_width_px == 4);
  CHECK(L.glint_fraction == 0.3);
}

TEST_CASE("the ideal preset renders the default frame", "[render][optics][default]") {
  LayoutSpec L;
  L.width = L.height = 256;
  L.robots = 12;
  L.seed = 21;
  const SceneSpec plain = random_scene(L);
  const SceneSpec ideal = optics_scene(preset("ideal"), L, 5);
  CHECK(render_scene(ideal).mosaic == render_scene(plain).mosaic);
  CHECK(mrt::tools::format_truth(truth_from_scene(ideal)) == mrt::tools::format_truth(truth_from_scene(plain)));
}

TEST_CASE("harsh frames are deterministic by seed", "[render][optics][determinism]") {
  LayoutSpec L;
  L.width = L.height = 512;
  L.robots = 16;
  L.seed = 31;
  const RenderedFrame a = render_scene(optics_scene(preset("harsh"), L, 3));
  CHECK(render_scene(optics_scene(preset("harsh"), L, 3)).mosaic == a.mosaic);
  CHECK(render_scene(optics_scene(preset("harsh"), L, 4)).mosaic != a.mosaic);  // another rig
  L.seed = 32;
  CHECK(render_scene(optics_scene(preset("harsh"), L, 3)).mosaic != a.mosaic);  // another frame
}

TEST_CASE("a 2048 x 2048 harsh frame renders whole", "[render][optics]") {
  // Its speed is a benchmark's business, not a test's (timed checks drift
  // with the machine's load).
  LayoutSpec L;
  L.seed = 5;
  const SceneSpec s = optics_scene(preset("harsh"), L, 1);
  REQUIRE(s.robots.size() == 64);
  const RenderedFrame f = render_scene(s);
  REQUIRE(f.mosaic.size() == 2048u * 2048u);
  const auto [lo, hi] = std::minmax_element(f.mosaic.begin(), f.mosaic.end());
  CHECK(int(*hi) - int(*lo) > 100);
}
