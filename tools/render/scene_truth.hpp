// Scenes <-> ground-truth files (tools/common's Truth).
#pragma once

#include "scene_spec.hpp"
#include "truth_json.hpp"

namespace mrt::render {

mrt::tools::Truth truth_from_scene(const SceneSpec& scene);

// Size, pattern, radius and robots from the truth; imaging settings stay at
// SceneSpec's defaults and there are no distractors (truth files hold none).
SceneSpec scene_from_truth(const mrt::tools::Truth& truth);

}  // namespace mrt::render
