// Random but valid scenes: where robots and distractors go.
#pragma once

#include <cstdint>
#include <vector>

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

  // Optics that decide where robots may go, copied into the scene (see
  // SceneSpec). With any distortion on, across_seams is ignored and every
  // robot keeps clear of what the other cameras see (below).
  double distortion[4] = {0, 0, 0, 0};
  double radius_scale[4] = {1, 1, 1, 1};  // R of each camera, for spacing and touching pairs
  // Imperfections of single robots, each on an exact share of the robots
  // chosen by seed. Each has its own random stream and the shares grow as
  // prefixes of one order, so sweeping one leaves the others as they were.
  double motion_blur_px = 0;   // a mover travels uniform [0, L] px per exposure, any direction
  double motion_fraction = 1;  // share of robots that move
  double cable_fraction = 0;   // share with a cable lying over the marker
  double cable_width_px = 2;
  double glint_fraction = 0;   // share with one specular glint on the marker
};

// What random_scene made of each robot (in the scene's robot order), for
// sequences that set the scene moving (sequence_motion.hpp).
struct LayoutRoles {
  enum Seam { NoSeam = -1, VerticalSeam = 0, HorizontalSeam = 1, FourCameraCorner = 2 };
  std::vector<int> partner;  // the other robot of its touching pair, -1 for none
  std::vector<int> seam;     // the seam it was put on (a Seam)
};

// Markers never overlap (centres >= R_a + R_b apart, R of each one's camera)
// and distractors keep 1.3R away from every marker centre. Positions are
// rounded to 1e-4 px and headings to 1e-6 rad, the precision of the truth
// files, so truth and image agree.
// With distortion, every robot's reach (its radius plus half the longest
// motion) stays at least its radius away from every other camera's view:
// the image of its centre through that camera's lens lies at least reach + R
// outside that camera's tile. (The lens shrinks distances, so that holds for
// the whole marker, and it keeps the centre at least 2R plus the other
// lens's overreach from the seam.) No marker then shows in two tiles or is
// cut by a seam.
// Throws std::invalid_argument for a bad spec and std::runtime_error when the
// robots or distractors do not fit.
// `roles`, when given, is filled with each robot's role.
SceneSpec random_scene(const LayoutSpec& spec, LayoutRoles* roles = nullptr);

// The per-robot imperfections of `spec` (motion, cables, glints, seeded by
// spec.seed) added to the robots of `scene`, as random_scene does; for
// scenes placed otherwise. Moving robots get motion_x, motion_y; cables (6R
// long, width cable_width_px) cross their marker through a point within
// 0.5R of its centre at a random angle; glints (sigma 1..2 px, +200) sit
// within 0.9R of the centre; R is the robot's camera's scaled radius.
// Throws std::invalid_argument for bad fractions, lengths or widths.
void add_robot_imperfections(const LayoutSpec& spec, SceneSpec& scene);

}  // namespace mrt::render
