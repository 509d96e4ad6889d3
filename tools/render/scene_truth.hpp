// Scenes <-> ground-truth files (tools/common's Truth).
#pragma once

#include "scene_spec.hpp"
#include "truth_json.hpp"

namespace mrt::render {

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
