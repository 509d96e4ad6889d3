#include "decode/id_elimination.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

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

// One ID space: 64 IDs of one ring colour (the colour offset included).
constexpr int kIdsPerColour = 64;

// An unknown robot of the matching pass: the free IDs it may be (those
// its cells do not rule out: behind its best by less than its largest
// allowed behind plus the evidence factor times its needed evidence; every
// free ID of its colour where the unlisted ones are that close too), and
// how far behind the ID given to it may fit.
struct Unknown {
  size_t pose;
  std::vector<int> ids;
  double max_behind;
};

// Kuhn's augmenting paths: `owner` (by ID) and `match` (by unknown) hold a
// matching of the unknowns to their IDs; returns whether `u` was matched.
bool augment(const std::vector<Unknown>& unknowns, size_t u, std::vector<int>& owner, std::vector<int>& match,
             std::vector<char>& seen) {
  for (int id : unknowns[u].ids) {
    if (seen[id]) continue;
    seen[id] = 1;
    if (owner[id] < 0 || augment(unknowns, static_cast<size_t>(owner[id]), owner, match, seen)) {
      owner[id] = static_cast<int>(u);
      match[u] = id;
      return true;
    }
  }
  return false;
}

// The IDs that can give way towards the targets marked in `reach`: the
// unknown matched to an ID may move to any other of its IDs, releasing
// its own, and so on; an ID reaches the targets where such a chain of
// moves ends on one. Marks them in `reach` too.
void reaching(const std::vector<int>& match, const std::vector<std::vector<size_t>>& wanted_by,
              std::vector<char>& reach) {
  std::vector<int> queue;
  for (size_t id = 0; id < reach.size(); ++id)
    if (reach[id]) queue.push_back(static_cast<int>(id));
  while (!queue.empty()) {
    const int to = queue.back();
    queue.pop_back();
    // The ID of every unknown that may also be `to` reaches it.
    for (size_t u : wanted_by[to]) {
      const int id = match[u];
      if (reach[id]) continue;
      reach[id] = 1;
      queue.push_back(id);
    }
  }
}

// The matching pass: each unknown robot is some ID of its `ids`, no two
// the same. Where that leaves one of its IDs alone (in every such
// assignment it is that one), it is given when it fits within max_behind.
// Nothing where no assignment exists (a cell misread so surely that the
// true ID is not among a robot's): the premise does not hold.
int assign_forced(std::vector<DecodedPose>& poses, std::unordered_set<int>& taken, const DecodeThresholds& th) {
  std::vector<Unknown> unknowns;
  int id_space = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const DecodedPose& p = poses[i];
    const IdAlternatives& alt = p.alternatives;
    if (p.id >= 0 || alt.count == 0 || std::isnan(p.heading)) continue;
    const bool lost_to_another = p.lost_id >= 0 && taken.count(p.lost_id) > 0;
    Unknown u{i, {}, (lost_to_another ? th.elimination_max_behind_after_conflict : th.elimination_max_behind) *
                         alt.needed_evidence};
    const double plausible = u.max_behind + th.elimination_evidence_factor * alt.needed_evidence;
    if (alt.unlisted_behind < plausible) {
      const int first = alt.ids[0].id / kIdsPerColour * kIdsPerColour;
      for (int id = first; id < first + kIdsPerColour; ++id)
        if (!taken.count(id) && id != p.lost_id) u.ids.push_back(id);
    } else {
      for (int k = 0; k < alt.count; ++k) {
        const int id = alt.ids[k].id;
        if (alt.ids[k].behind < plausible && !taken.count(id) && id != p.lost_id) u.ids.push_back(id);
      }
    }
    if (u.ids.empty()) return 0;  // a robot no free ID fits: the premise does not hold
    for (int id : u.ids) id_space = std::max(id_space, id + 1);
    unknowns.push_back(std::move(u));
  }
  if (unknowns.size() < 2) return 0;  // one alone: the rounds before saw all it could
  std::vector<int> owner(id_space, -1), match(unknowns.size(), -1);
  std::vector<char> seen(id_space);
  for (size_t u = 0; u < unknowns.size(); ++u) {
    std::fill(seen.begin(), seen.end(), 0);
    if (!augment(unknowns, u, owner, match, seen)) return 0;
  }
  std::vector<std::vector<size_t>> wanted_by(id_space);
  for (size_t u = 0; u < unknowns.size(); ++u)
    for (int id : unknowns[u].ids) wanted_by[id].push_back(u);
  // An unknown may be another of its IDs than the one matched where that
  // ID can give way to an ID no unknown was matched to, or to its own.
  std::vector<char> to_free(id_space, 0);
  for (int id = 0; id < id_space; ++id) to_free[id] = owner[id] < 0 && !wanted_by[id].empty();
  reaching(match, wanted_by, to_free);
  int given = 0;
  std::vector<char> to_own(id_space);
  for (size_t u = 0; u < unknowns.size(); ++u) {
    const Unknown& unk = unknowns[u];
    bool alone = true;
    for (int id : unk.ids) alone &= id == match[u] || !to_free[id];
    if (!alone) continue;
    std::fill(to_own.begin(), to_own.end(), 0);
    to_own[match[u]] = 1;
    reaching(match, wanted_by, to_own);
    for (int id : unk.ids) alone &= id == match[u] || !to_own[id];
    if (!alone) continue;
    DecodedPose& p = poses[unk.pose];
    const IdAlternatives& alt = p.alternatives;
    // Its evidence: against the free IDs its cells ruled out (those they
    // allow, the other robots did).
    double behind = HUGE_VAL, runner_up = alt.unlisted_behind;
    for (int k = 0; k < alt.count; ++k) {
      const int id = alt.ids[k].id;
      if (id == match[u])
        behind = alt.ids[k].behind;
      else if (!taken.count(id) && id != p.lost_id && std::find(unk.ids.begin(), unk.ids.end(), id) == unk.ids.end())
        runner_up = std::min(runner_up, alt.ids[k].behind);
    }
    if (!(behind < unk.max_behind)) continue;
    p.id = match[u];
    p.id_evidence = static_cast<float>(std::max(0.0, runner_up - behind));
    p.alternatives.count = 0;
    p.id_by_elimination = true;
    ++given;
  }
  for (const Unknown& unk : unknowns)
    if (poses[unk.pose].id >= 0) taken.insert(poses[unk.pose].id);
  return given;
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
    // Where the rounds stop, robots narrowed alike may still leave one
    // another one ID each.
    if (!changed) {
      const int forced = assign_forced(poses, taken, th);
      given += forced;
      changed = forced > 0;
    }
  }
  return given;
}

}  // namespace decode
}  // namespace mrt
