// Scenes <-> ground-truth files (tools/common's Truth).
#pragma once

#include <cmath>

#include "scene_spec.hpp"
#include "truth_json.hpp"

namespace mrt::render {

// The precision of the truth files and of the scenes the layout makes (so
// their rounded truth is exact): v rounded to 1 / scale. Dividing by the
// integer scale (not multiplying by 1e-4) gives the double nearest
// k / scale, which prints with exactly the intended decimals.
inline double quantise(double v, double scale) { return std::round(v * scale) / scale; }

// A heading rounded to 1e-6 rad, kept in (-pi, pi]: rounding may push it
// just past pi (it then wraps to just above -pi) or onto -pi.
inline double quantise_heading(double h) {
  h = quantise(h, 1e6);
  return h > M_PI ? quantise(h - 2 * M_PI, 1e6) : h <= -M_PI ? quantise(h + 2 * M_PI, 1e6) : h;
}

// What the frame shows (marker_view.hpp's image_pose): each robot's centre
// through its camera's lens, the heading of its squashed and distorted
// forward axis, and, where radius scales or lenses are on, its apparent
// radius ("radius"; radius_px stays the nominal R). Motion does not enter:
// poses are at mid-exposure.
mrt::tools::Truth truth_from_scene(const SceneSpec& scene);

// Size, pattern, radius and robots from the truth; imaging settings stay at
// SceneSpec's defaults and there are no distractors (truth files hold none).
// Per-robot radii are not read back: they follow from the optics.
SceneSpec scene_from_truth(const mrt::tools::Truth& truth);

}  // namespace mrt::render
