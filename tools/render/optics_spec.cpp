#include "optics_spec.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "rng.hpp"

namespace mrt::render {

CameraRange same_for_all(double value) { return drawn_from(value, value); }

CameraRange drawn_from(double lo, double hi) { return {{lo, lo, lo, lo}, {hi, hi, hi, hi}}; }

bool apply_optics_preset(const std::string& name, OpticsSpec& o) {
  OpticsSpec p;
  if (name == "moderate") {
    p.distortion = same_for_all(0.06);
    p.radius_scale = drawn_from(0.95, 1.05);
    p.tilt_deg = 10;
    p.blur_sigma = 1.0;
    p.motion_blur_px = 4;
    p.cable_fraction = 0.1;
    p.cable_width_px = 2;
    p.glint_fraction = 0.1;
    p.exposure = drawn_from(0.7, 1.4);
    for (CameraRange& c : p.white_balance) c = drawn_from(0.9, 1.1);
    p.noise_sigma = 4;
  } else if (name == "harsh") {
    p.distortion = same_for_all(0.10);
    p.radius_scale = drawn_from(0.9, 1.1);
    p.tilt_deg = 20;
    p.blur_sigma = 1.6;
    p.motion_blur_px = 8;
    p.cable_fraction = 0.3;
    p.cable_width_px = 4;
    p.glint_fraction = 0.3;
    p.exposure = drawn_from(0.5, 1.8);
    for (CameraRange& c : p.white_balance) c = drawn_from(0.7, 1.3);
    p.noise_sigma = 8;
  } else if (name != "ideal") {
    return false;
  }
  o = p;
  return true;
}

void apply_optics(const OpticsSpec& o, uint64_t seed, LayoutSpec& layout, SceneSpec& imaging) {
  // The same draws in the same order whatever the ranges: a degenerate range
  // gives its value exactly, and the other cameras keep theirs.
  Rng rng = Rng::stream(seed, 0x0971C5ull);
  auto draw = [&](const CameraRange& r, int k) { return rng.uniform(r.lo[k], r.hi[k]); };
  for (int k = 0; k < 4; ++k) {
    layout.distortion[k] = imaging.distortion[k] = draw(o.distortion, k);
    layout.radius_scale[k] = imaging.radius_scale[k] = draw(o.radius_scale, k);
    imaging.tilt_direction[k] = rng.uniform(-M_PI, M_PI);
    imaging.exposure[k] = draw(o.exposure, k);
    for (int c = 0; c < 3; ++c) imaging.white_balance[k][c] = draw(o.white_balance[c], k);
  }
  imaging.tilt_deg = o.tilt_deg;
  imaging.blur_sigma = o.blur_sigma;
  imaging.noise_sigma = o.noise_sigma;
  layout.motion_blur_px = o.motion_blur_px;
  layout.motion_fraction = o.motion_fraction;
  layout.cable_fraction = o.cable_fraction;
  layout.cable_width_px = o.cable_width_px;
  layout.glint_fraction = o.glint_fraction;
}

void copy_imaging(const SceneSpec& from, SceneSpec& to) {
  to.noise_sigma = from.noise_sigma;
  to.blur_sigma = from.blur_sigma;
  to.floor_level = from.floor_level;
  to.floor_texture = from.floor_texture;
  to.light_gradient = from.light_gradient;
  to.tilt_deg = from.tilt_deg;
  auto copy = [](const auto& a, auto& b) { std::copy(std::begin(a), std::end(a), std::begin(b)); };
  copy(from.camera_gain, to.camera_gain);
  copy(from.distortion, to.distortion);
  copy(from.radius_scale, to.radius_scale);
  copy(from.tilt_direction, to.tilt_direction);
  copy(from.exposure, to.exposure);
  for (int k = 0; k < 4; ++k) copy(from.white_balance[k], to.white_balance[k]);
}

}  // namespace mrt::render
