// Scores a filter's tracks against the known trajectories, frame by frame,
// as shared/tools/score_tracks.py does for rendered sequences: each robot is
// matched to the nearest track within 0.5 R; a robot's matched track number
// changing is an ID switch, a robot left uncovered after it was covered is
// a loss (frames it is hidden in are counted apart), and position and
// velocity errors are gathered over the robots seen.
#pragma once

#include <map>
#include <vector>

#include "mrt/mrt.h"
#include "synthetic_world.hpp"

namespace mrt::track::testing {

struct TrackScore {
  long robot_frames = 0, covered = 0, id_correct = 0;
  long id_switches = 0, lost = 0, hidden_frames = 0, hidden_covered = 0;
  std::vector<double> position_errors;   // px, robots not hidden, after the warm-up
  std::vector<double> detected_position_errors;  // px, of those, the ones detected in the frame
  std::vector<double> velocity_errors;   // px/s, the same robots
  std::vector<double> speeds;            // px/s, true speed for each velocity error
  std::map<int, uint32_t> last_track;    // robot index -> its track number
  std::map<int, bool> was_confirmed;     // robot index -> a confirmed track covered it
};

class TrackScorer {
 public:
  TrackScorer(double radius_px, int warmup_frames) : radius_px_(radius_px), warmup_frames_(warmup_frames) {}
  // One frame: `hidden` says which robots were not detected on purpose,
  // `detected` which were; ids[i] is robot i's true ID. A loss is a robot
  // left uncovered (not hidden) after a confirmed track covered it: a track
  // of one pose knows no velocity yet, so a robot dropped in its second
  // frame may be left behind.
  void add(int frame, const std::vector<RobotTruth> &truth, const std::vector<bool> &hidden,
           const std::vector<bool> &detected, const std::vector<int> &ids, const std::vector<mrt_track> &tracks);
  const TrackScore &score() const { return score_; }

 private:
  double radius_px_;
  int warmup_frames_;
  TrackScore score_;
};

// The value below which share `q` of `values` lies.
double quantile(std::vector<double> values, double q);
double rms(const std::vector<double> &values);

}  // namespace mrt::track::testing
