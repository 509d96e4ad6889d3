// A rendered sequence: the start laid out by random_scene, driven by
// simulate_motion, faults from plan_faults, and each frame's scene and truth
// (shared/testdata/seq16's format: "fps", and per robot "vx", "vy",
// "visible").
#pragma once

#include "scene_layout.hpp"
#include "scene_spec.hpp"
#include "sequence_faults.hpp"
#include "sequence_motion.hpp"
#include "sequence_spec.hpp"
#include "truth_json.hpp"

namespace mrt::render {

struct Sequence {
  SequenceSpec spec;
  LayoutSpec layout;      // as laid out (wall margin, no layout motion); cables and glints per frame
  SceneSpec base;         // what every frame shares: size, pattern, radius, distractors, imaging, seed
  std::vector<RobotSpec> robots;  // IDs and colours, in the motion's robot order
  MotionArena arena;
  MotionTrace motion;
  FaultPlan faults;
};

// Lays out frame 0's robots with `layout` (seeded by spec.seed; touching pairs
// start in convoy, robots put on a seam head across it), drives them and
// plans the faults. `imaging` holds the optics (apply_optics). Lens
// distortion and radius scales are refused: robots cross the seams, where a
// lens would show them twice, and touch at one R. Throws
// std::invalid_argument naming the bad setting, std::runtime_error when the
// robots do not fit.
Sequence make_sequence(const SequenceSpec& spec, const LayoutSpec& layout, const SceneSpec& imaging,
                       mrt_bayer bayer);

// Frame `frame`'s scene: every shown robot at its pose (rounded to the truth
// files' 1e-4 px and 1e-6 rad), smeared over velocity * exposure, with its
// printed barcode; the scene's noise is the frame's own. Hidden robots are
// left out.
SceneSpec sequence_frame_scene(const Sequence& seq, long frame);

// Frame `frame`'s truth: every robot, hidden ones with "visible": false, the
// real ID whatever is printed, "vx", "vy" rounded to 1e-3 px/s, and "fps".
mrt::tools::Truth sequence_frame_truth(const Sequence& seq, long frame);

}  // namespace mrt::render
