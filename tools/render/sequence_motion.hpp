// Robots driving over a sequence: smooth trajectories from a seeded motion
// program (segments of constant turn rate and acceleration), bounces off the
// arena walls and off each other, and touching pairs driving in convoy
// (sequence_spec.hpp says how). Pure geometry: no images, no IDs.
#pragma once

#include <utility>
#include <vector>

#include "sequence_spec.hpp"

namespace mrt::render {

// Where robots may go: centres within [wall_margin, size - 1 - wall_margin]
// on each axis, and at least contact_distance apart (2 R: markers touch).
struct MotionArena {
  double width = 0, height = 0;
  double wall_margin = 0;
  double contact_distance = 0;
};

// Where the robots are when the sequence starts, one substep before frame 0
// (see simulate_motion): centres, headings (= directions of travel),
// and the touching pairs that start in convoy (partner index or -1).
struct MotionStart {
  std::vector<double> x, y, heading;
  std::vector<int> partner;
};

// A robot at a frame's instant (mid-exposure). (vx, vy) is its velocity
// then, px/s, the mean of the substeps on either side of the instant; the
// heading is its direction.
struct RobotState {
  double x = 0, y = 0, vx = 0, vy = 0, heading = 0;
};

struct MotionEvent {
  enum Kind { WallBounce, RobotBounce, ConvoyFormed, ConvoyEnded } kind;
  double time_s;  // frame k is at k / fps
  int a, b;       // the robots (b = -1 for a wall)
};

struct MotionTrace {
  double substep_s = 0;
  std::vector<std::vector<RobotState>> frames;  // [frame][robot]
  // The convoys (leader, follower) driving at each frame's instant.
  std::vector<std::vector<std::pair<int, int>>> convoys;
  std::vector<MotionEvent> events;  // in time order
};

// Integrates from one substep before frame 0 (the start's poses) to the
// last frame, in SequenceSpec::substeps_per_frame substeps per frame:
// velocities are held over a substep and change between substeps (turns,
// accelerations); contacts within a substep are found at their exact time
// and resolved there: a robot's velocity component into a wall or into
// another robot is reflected (so speeds are kept), or two free robots that
// meet form a convoy while fewer convoys drive than the start had pairs.
// Deterministic for a spec and start. Throws std::invalid_argument for a bad
// spec or start (a robot outside the arena, two closer than the contact
// distance) and std::runtime_error when contacts do not resolve.
MotionTrace simulate_motion(const SequenceSpec& spec, const MotionArena& arena, const MotionStart& start);

}  // namespace mrt::render
