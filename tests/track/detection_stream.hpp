// A decoder's output made from known trajectories: each robot's pose with
// Gaussian position and heading noise, some poses dropped, some IDs misread
// or unread, some headings unread, one robot hidden for a while. Seeded, so
// every run sees the same stream.
#pragma once

#include <random>
#include <vector>

#include "mrt/mrt.h"
#include "synthetic_world.hpp"

namespace mrt::track::testing {

struct StreamFaults {
  double position_noise_px = 0.1;  // per axis, RMS: the decoder's single-frame RMS (0.02 .. 0.3 px)
  double heading_noise_rad = 0.01;
  double dropped = 0.02;       // share of poses not detected
  double wrong_id = 0.005;     // share read as another robot's ID
  double unknown_id = 0.005;   // share read as MRT_ID_UNKNOWN
  double no_heading = 0.01;    // share with a NaN heading
  int hidden_robot = -1;       // this robot is not detected from hidden_from_s for hidden_for_s
  double hidden_from_s = 0, hidden_for_s = 0;
  int ids = 64;                // robot k carries ID k % ids, red below 64 robots' worth, blue after
};

// The ID robot `index` carries.
int robot_id(int index, const StreamFaults &faults);

class DetectionStream {
 public:
  DetectionStream(const StreamFaults &faults, unsigned seed) : faults_(faults), rng_(seed) {}
  // The poses of `truth` one frame detects at time t; `errors` gets the
  // position error of each pose made (for the single-frame RMS).
  std::vector<mrt_pose> detect(const std::vector<RobotTruth> &truth, double t, std::vector<double> &errors);
  bool hidden(int index, double t) const;
  // Per robot of the last detect() call: whether a pose was made for it.
  const std::vector<bool> &detected() const { return detected_; }

 private:
  StreamFaults faults_;
  std::mt19937 rng_;
  std::vector<bool> detected_;
};

}  // namespace mrt::track::testing
