// Global association of a frame's poses to the tracks. Only the pairs the
// gates let through are given; they fall apart into groups that compete for
// each other's poses (touching or crossing robots, a coasting track near a
// new pose), and each group is solved exactly, as a minimum-cost assignment
// in which leaving a track or a pose out costs more than any pair. So the
// assignment takes as many gated pairs as it can and, among those, the
// cheapest: two touching robots whose predictions are a near tie are
// resolved together, never one greedily before the other. Groups are small
// (most are one track and one pose), so a frame of 256 robots costs
// microseconds.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "track/min_cost_assignment.hpp"

namespace mrt::track {

struct GatedPair {
  uint32_t track, pose;
  double cost;  // the pair's own part (assign() adds the track's)
};

class Association {
 public:
  // Fills pose_of_track (size tracks, -1 where none) and track_of_pose
  // (size poses, -1 where none). A pair's cost is its own part plus
  // track_cost(its track), the part all of a track's pairs share (the
  // prediction's log determinant), capped below FilterConfig::kMissCost;
  // only a pair that competes needs it, so track_cost is asked for those
  // alone. Reorders and shortens pairs (scratch).
  void assign(uint32_t tracks, uint32_t poses, std::vector<GatedPair> &pairs,
              const std::function<double(uint32_t track)> &track_cost, std::vector<int> &pose_of_track,
              std::vector<int> &track_of_pose);

 private:
  uint32_t root(uint32_t node);
  void solve_group(const GatedPair *begin, const GatedPair *end, std::vector<int> &pose_of_track,
                   std::vector<int> &track_of_pose);

  std::vector<uint32_t> pairs_of_track_, pairs_of_pose_;
  std::vector<uint32_t> parent_, group_of_track_;
  std::vector<int> local_track_, local_pose_;
  std::vector<uint32_t> group_tracks_, group_poses_;
  std::vector<double> cost_;
  MinCostAssignment solver_;
};

}  // namespace mrt::track
