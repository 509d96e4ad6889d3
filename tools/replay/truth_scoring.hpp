// --truth: scores each frame's poses against DIR/NAME.json with tools/common's
// Scorer, frame for frame as shared/tools/score.py does.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "common/pose_score.hpp"
#include "mrt/mrt.h"

namespace mrt::replay {

class TruthScoring {
 public:
  // Fails when dir is not a folder.
  bool open(const std::string& dir, std::string& error);

  // A source whose NAME.json is missing is skipped (as score.py does); an
  // unreadable truth file is an error.
  bool add(const std::string& source, const std::vector<mrt_pose>& poses, std::string& error);

  // Adds the truth files no frame matched as all-missed, then summarises.
  bool finish(tools::Summary& out, std::string& error);

 private:
  std::string dir_;
  tools::Scorer scorer_;
  std::set<std::string> seen_;
};

// "precision 100.000 %, recall ..." for the stderr summary.
std::string format_score_text(const tools::Summary& s);
// score.py's JSON line (same keys, values rounded to 3 decimals).
std::string format_score_json(const tools::Summary& s);
bool write_score_json(const std::string& path, const tools::Summary& s, std::string& error);

}  // namespace mrt::replay
