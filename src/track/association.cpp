#include "track/association.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>

#include "track/filter_config.hpp"

namespace mrt::track {

namespace {
// A pair the gates did not allow: never chosen while leaving out is possible.
constexpr double kForbidden = 1e12;
}  // namespace

uint32_t Association::root(uint32_t node) {
  while (parent_[node] != node) {
    parent_[node] = parent_[parent_[node]];
    node = parent_[node];
  }
  return node;
}

void Association::assign(uint32_t tracks, uint32_t poses, std::vector<GatedPair> &pairs,
                         const std::function<double(uint32_t)> &track_cost, std::vector<int> &pose_of_track,
                         std::vector<int> &track_of_pose) {
  pose_of_track.assign(tracks, -1);
  track_of_pose.assign(poses, -1);
  // The usual pair: its track gates no other pose and its pose no other
  // track, so it is a group of its own and taken as it is; only the rest
  // (touching, crossing or coasting robots) go through the groups below.
  pairs_of_track_.assign(tracks, 0);
  pairs_of_pose_.assign(poses, 0);
  for (const GatedPair &p : pairs) {
    ++pairs_of_track_[p.track];
    ++pairs_of_pose_[p.pose];
  }
  size_t competing = 0;
  for (const GatedPair &p : pairs) {
    if (pairs_of_track_[p.track] == 1 && pairs_of_pose_[p.pose] == 1) {
      pose_of_track[p.track] = int(p.pose);
      track_of_pose[p.pose] = int(p.track);
    } else {
      pairs[competing++] = p;
    }
  }
  pairs.resize(competing);
  if (pairs.empty()) return;
  for (GatedPair &p : pairs) p.cost = std::min(p.cost + track_cost(p.track), 0.5 * FilterConfig::kMissCost);
  // Nodes: tracks 0 .. tracks-1, then poses.
  parent_.resize(size_t(tracks) + poses);
  for (uint32_t i = 0; i < tracks + poses; ++i) parent_[i] = i;
  for (const GatedPair &p : pairs) {
    const uint32_t a = root(p.track), b = root(tracks + p.pose);
    if (a != b) parent_[a] = b;
  }
  // Pairs by group (the track's root), then solved group by group.
  group_of_track_.resize(tracks);
  for (uint32_t t = 0; t < tracks; ++t) group_of_track_[t] = root(t);
  std::sort(pairs.begin(), pairs.end(), [&](const GatedPair &a, const GatedPair &b) {
    const uint32_t ra = group_of_track_[a.track], rb = group_of_track_[b.track];
    return ra != rb ? ra < rb : (a.track != b.track ? a.track < b.track : a.pose < b.pose);
  });
  local_track_.assign(tracks, -1);
  local_pose_.assign(poses, -1);
  for (size_t i = 0; i < pairs.size();) {
    const uint32_t group = group_of_track_[pairs[i].track];
    size_t j = i + 1;
    while (j < pairs.size() && group_of_track_[pairs[j].track] == group) ++j;
    solve_group(pairs.data() + i, pairs.data() + j, pose_of_track, track_of_pose);
    i = j;
  }
}

void Association::solve_group(const GatedPair *begin, const GatedPair *end, std::vector<int> &pose_of_track,
                              std::vector<int> &track_of_pose) {
  group_tracks_.clear();
  group_poses_.clear();
  for (const GatedPair *p = begin; p != end; ++p) {
    if (local_track_[p->track] < 0) {
      local_track_[p->track] = int(group_tracks_.size());
      group_tracks_.push_back(p->track);
    }
    if (local_pose_[p->pose] < 0) {
      local_pose_[p->pose] = int(group_poses_.size());
      group_poses_.push_back(p->pose);
    }
  }
  // Square matrix: rows are the tracks, then each pose's "left out";
  // columns the poses, then each track's "left out".
  const int a = int(group_tracks_.size()), b = int(group_poses_.size()), n = a + b;
  cost_.assign(size_t(n) * size_t(n), kForbidden);
  for (const GatedPair *p = begin; p != end; ++p)
    cost_[size_t(local_track_[p->track]) * size_t(n) + size_t(local_pose_[p->pose])] = p->cost;
  for (int t = 0; t < a; ++t) cost_[size_t(t) * size_t(n) + size_t(b + t)] = FilterConfig::kMissCost;
  for (int q = 0; q < b; ++q) {
    const size_t row = size_t(a + q) * size_t(n);
    cost_[row + size_t(q)] = FilterConfig::kMissCost;
    for (int t = 0; t < a; ++t) cost_[row + size_t(b + t)] = 0;
  }
  const std::vector<int> &col = solver_.solve(cost_, n);
  for (int t = 0; t < a; ++t) {
    const int q = col[size_t(t)];
    if (q < b && cost_[size_t(t) * size_t(n) + size_t(q)] < kForbidden) {
      pose_of_track[group_tracks_[size_t(t)]] = int(group_poses_[size_t(q)]);
      track_of_pose[group_poses_[size_t(q)]] = int(group_tracks_[size_t(t)]);
    }
  }
  for (uint32_t t : group_tracks_) local_track_[t] = -1;
  for (uint32_t q : group_poses_) local_pose_[q] = -1;
}

}  // namespace mrt::track
