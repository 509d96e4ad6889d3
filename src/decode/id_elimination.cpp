#include "decode/id_elimination.hpp"

#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace mrt {
namespace decode {

namespace {

// The best ID of `alt` that `taken` lacks, other than `lost_id` (behind
// the read's best as listed), and its evidence against every other free ID
// (listed or not); id -1 when none is free.
struct FreeId {
  int id = -1;
  double behind = 0, evidence = 0;
};

FreeId best_free(const IdAlternatives& alt, const std::unordered_set<int>& taken, int lost_id) {
  FreeId best;
  double runner_up = alt.unlisted_behind;
  for (int k = 0; k < alt.count; ++k) {
    if (taken.count(alt.ids[k].id) || alt.ids[k].id == lost_id) continue;
    if (best.id < 0) {
      best.id = alt.ids[k].id;
      best.behind = alt.ids[k].behind;
    } else {
      runner_up = alt.ids[k].behind;  // listed best first: the next free one
      break;
    }
  }
  best.evidence = runner_up - best.behind;
  return best;
}

}  // namespace

int assign_ids_by_elimination(std::vector<DecodedPose>& poses, const DecodeThresholds& th) {
  std::unordered_set<int> taken;
  for (const DecodedPose& p : poses)
    if (p.id >= 0) taken.insert(p.id);
  int given = 0;
  for (bool changed = true; changed;) {
    changed = false;
    // Proposals of this round: ID -> the poses it would go to.
    std::unordered_map<int, std::vector<size_t>> proposed;
    std::vector<double> evidence(poses.size(), 0);
    for (size_t i = 0; i < poses.size(); ++i) {
      const DecodedPose& p = poses[i];
      const IdAlternatives& alt = p.alternatives;
      if (p.id >= 0 || alt.count == 0 || std::isnan(p.heading)) continue;
      const FreeId free = best_free(alt, taken, p.lost_id);
      // Its read ID held by another robot: that read showed this one's best
      // cells wrong. (Two reads alike, neither holding it, showed only that
      // one of them is; the one that is right would take a wrong next ID.)
      const bool lost_to_another = p.lost_id >= 0 && taken.count(p.lost_id) > 0;
      const double max_behind =
          lost_to_another ? th.elimination_max_behind_after_conflict : th.elimination_max_behind;
      if (free.id < 0 || !(free.behind < max_behind * alt.needed_evidence) ||
          !(free.evidence >= th.elimination_evidence_factor * alt.needed_evidence))
        continue;
      proposed[free.id].push_back(i);
      evidence[i] = free.evidence;
    }
    for (const auto& entry : proposed) {
      // Two robots left with the same ID: neither is sure.
      if (entry.second.size() != 1) continue;
      DecodedPose& p = poses[entry.second[0]];
      p.id = entry.first;
      p.id_evidence = static_cast<float>(evidence[entry.second[0]]);
      p.alternatives.count = 0;
      p.id_by_elimination = true;
      taken.insert(entry.first);
      ++given;
      changed = true;
    }
  }
  return given;
}

}  // namespace decode
}  // namespace mrt
