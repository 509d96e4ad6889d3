// The optics of a real lab rig as mrt-render's options and presets ask for
// them, and how they become concrete layout and scene settings.
#pragma once

#include <cstdint>
#include <string>

#include "scene_layout.hpp"
#include "scene_spec.hpp"

namespace mrt::render {

// A per-camera setting: camera k (0 TL, 1 TR, 2 BL, 3 BR) gets a value drawn
// from [lo[k], hi[k]]; lo == hi is exactly that value.
struct CameraRange {
  double lo[4], hi[4];
};
CameraRange same_for_all(double value);
CameraRange drawn_from(double lo, double hi);  // each camera its own value

// Defaults are the renderer's defaults: ideal optics.
struct OpticsSpec {
  CameraRange distortion = same_for_all(0);    // barrel d at the tile's edge midpoint (tile_lens.hpp)
  CameraRange radius_scale = same_for_all(1);  // apparent marker radius over the nominal R
  double tilt_deg = 0;                         // about an axis drawn per camera
  double blur_sigma = 0.7;                     // defocus, Gaussian sigma in px
  double motion_blur_px = 0;                   // longest travel per exposure
  double motion_fraction = 1;                  // share of robots that move
  double cable_fraction = 0, cable_width_px = 2;
  double glint_fraction = 0;
  CameraRange exposure = same_for_all(1);
  CameraRange white_balance[3] = {same_for_all(1), same_for_all(1), same_for_all(1)};  // R, G, B
  double noise_sigma = 3;                      // read noise, 8-bit levels
};

// Sets every field of `optics` to the preset `name`; false (and `optics`
// untouched) for an unknown name. Ranges are per camera, drawn by seed.
//   ideal     the defaults above: no distortion, radius scale 1, no tilt,
//             defocus 0.7, no motion, cables or glints, exposure 1, white
//             balance 1, noise 3
//   moderate  distortion 0.06, radius scale 0.95..1.05, tilt 10 deg,
//             defocus 1.0, motion blur up to 4 px on every robot, cables on
//             10 % at 2 px, glints on 10 %, exposure 0.7..1.4, white balance
//             0.9..1.1 per channel, noise 4
//   harsh     distortion 0.10, radius scale 0.9..1.1, tilt 20 deg, defocus
//             1.6, motion blur up to 8 px on every robot, cables on 30 % at
//             4 px, glints on 30 %, exposure 0.5..1.8, white balance 0.7..1.3
//             per channel, noise 8
bool apply_optics_preset(const std::string& name, OpticsSpec& optics);

// Draws the rig from `seed` (each camera's value in every range, each
// camera's tilt direction) and hands the layout its share (distortion and
// radius scales, which decide where robots may go; motion, cables, glints)
// and `imaging` the rest, with the same distortion and radius scales. Same
// spec and seed, same rig: a run keeps one rig over all its frames.
void apply_optics(const OpticsSpec& optics, uint64_t seed, LayoutSpec& layout, SceneSpec& imaging);

// Every imaging field of `imaging` onto a frame's `scene`: all but its size,
// pattern, radius, seed and what lies in it (robots, distractors, cables,
// glints).
void copy_imaging(const SceneSpec& imaging, SceneSpec& scene);

}  // namespace mrt::render
