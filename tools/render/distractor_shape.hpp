// Geometry of distractor shapes, shared by the layout (keep-out checks) and
// the rasteriser (coverage).
#pragma once

#include "scene_spec.hpp"

namespace mrt::render {

// Signed distance in px from (x, y) to the shape's edge: negative inside.
double distractor_distance(const Distractor& d, double x, double y);

// Half-size of an axis-aligned box around the centre that holds the shape.
double distractor_extent(const Distractor& d);

}  // namespace mrt::render
