// Random but valid scenes: where robots and distractors go.
#pragma once

#include <cstdint>

#include "scene_spec.hpp"

namespace mrt::render {

struct LayoutSpec {
  int width = 2048, height = 2048;
  int robots = 64;
  double radius_px = 13.0;
  double touching_fraction = 0.3;  // share of robots placed in touching pairs (2.0R..2.1R)
  bool across_seams = true;        // put some robots on the 2x2 camera seams
  int distractors = 3;             // cycles disc, rectangle, line
  double blue_fraction = 0.0;      // share of blue rings
  bool unique_ids = true;          // unique per colour while 64 ids last
  uint64_t seed = 1;
  double margin_r = 1.5;           // centres at least this many R from the frame edge
};

// Markers never overlap (centres >= 2R apart) and distractors keep 1.3R away
// from every marker centre. Positions are rounded to 1e-4 px and headings to
// 1e-6 rad, the precision of the truth files, so truth and image agree.
// Throws std::invalid_argument for a bad spec and std::runtime_error when the
// robots or distractors do not fit.
SceneSpec random_scene(const LayoutSpec& spec);

}  // namespace mrt::render
