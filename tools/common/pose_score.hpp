// C++ port of shared/tools/score.py: matching and the summary it prints.
#pragma once

#include <optional>
#include <vector>

#include "truth_json.hpp"

namespace mrt::tools {

struct ScoredPose {
  int id = 0;  // compared as is with TruthRobot::id, as score.py does; < 0 is unknown
  double x = 0, y = 0, heading = 0;
  bool has_heading = true;
};

struct PoseMatch {
  int truth_index, pose_index;
  double distance;
};

// One-to-one, nearest pair first, pairs farther than max_dist never match.
// Ties are broken by truth index then pose index, like score.py's tuple sort.
std::vector<PoseMatch> match_poses(const std::vector<TruthRobot>& truth,
                                   const std::vector<ScoredPose>& poses, double max_dist);

struct FrameScore {
  int tp = 0, fp = 0, fn = 0;
  int id_correct = 0, id_unknown = 0, id_wrong = 0;  // over true positives
  std::vector<PoseMatch> matches;
};

// Percentages (0..100) like score.py, without its rounding to 3 decimals.
struct Summary {
  int frames = 0;
  double precision = 0, recall = 0;                // per-frame means
  double pooled_precision = 0, pooled_recall = 0;  // over all frames' counts
  double id_accuracy = 0;                          // over true positives
  double id_unknown = 0, id_wrong = 0;             // over true positives: -1, and another robot's
  double pos_rms_px = 0;
  std::optional<double> heading_rms_deg;           // absent when no match had a heading
  int tp = 0, fp = 0, fn = 0;
};

class Scorer {
 public:
  // Matches at most 0.5 * truth.radius_px.
  FrameScore add_frame(const Truth& truth, const std::vector<ScoredPose>& poses);
  // A frame with truth but no tracker output: all of its robots are missed.
  void add_missing_frame(const Truth& truth);
  Summary summary() const;

 private:
  std::vector<double> per_p_, per_r_, pos2_, head2_;
  int tp_ = 0, fp_ = 0, fn_ = 0, idok_ = 0, idunk_ = 0, idbad_ = 0, frames_ = 0;
};

}  // namespace mrt::tools
