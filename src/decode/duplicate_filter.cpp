#include "decode/duplicate_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace mrt {
namespace decode {

void remove_duplicates(std::vector<DecodedPose>& poses, float radius_px, std::vector<DecodedPose>* removed) {
  const size_t n = poses.size();
  if (n < 2) return;
  const double min_dist = 0.5 * (std::isfinite(radius_px) && radius_px > 0 ? radius_px : 0.0f);
  if (!(min_dist > 0)) return;

  // Most confident first; a pose survives unless a survivor lies within
  // min_dist. Grid cells of side min_dist make that a 3 x 3 lookup.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return poses[a].confidence > poses[b].confidence;
  });
  auto cell = [&](double v) { return static_cast<int64_t>(std::floor(v / min_dist)); };
  auto key = [](int64_t cx, int64_t cy) { return (static_cast<uint64_t>(cx) << 32) ^ static_cast<uint64_t>(cy & 0xffffffff); };
  std::unordered_map<uint64_t, std::vector<size_t>> grid;
  std::vector<char> keep(n, 0);
  for (size_t i : order) {
    const DecodedPose& p = poses[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const int64_t cx = cell(p.x), cy = cell(p.y);
    bool duplicate = false;
    for (int64_t dy = -1; dy <= 1 && !duplicate; ++dy) {
      for (int64_t dx = -1; dx <= 1 && !duplicate; ++dx) {
        auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (size_t j : it->second) {
          if (std::hypot(poses[j].x - p.x, poses[j].y - p.y) < min_dist) {
            duplicate = true;
            break;
          }
        }
      }
    }
    if (duplicate) continue;
    keep[i] = 1;
    grid[key(cx, cy)].push_back(i);
  }
  size_t w = 0;
  for (size_t i = 0; i < n; ++i) {
    if (keep[i])
      poses[w++] = poses[i];
    else if (removed)
      removed->push_back(poses[i]);
  }
  poses.resize(w);
}

int resolve_id_conflicts(std::vector<DecodedPose>& poses) {
  std::unordered_map<int, std::vector<size_t>> by_id;
  for (size_t i = 0; i < poses.size(); ++i)
    if (poses[i].id >= 0) by_id[poses[i].id].push_back(i);
  int cleared = 0;
  for (auto& entry : by_id) {
    std::vector<size_t>& claim = entry.second;
    if (claim.size() < 2) continue;
    std::stable_sort(claim.begin(), claim.end(),
                     [&](size_t a, size_t b) { return poses[a].id_evidence > poses[b].id_evidence; });
    const bool first_holds = poses[claim[0]].id_evidence >= kConflictEvidenceRatio * poses[claim[1]].id_evidence;
    for (size_t k = first_holds ? 1 : 0; k < claim.size(); ++k) {
      DecodedPose& p = poses[claim[k]];
      p.lost_id = p.id;
      p.id = MRT_ID_UNKNOWN;
      p.id_evidence = 0;
      p.id_conflict = true;
      ++cleared;
    }
  }
  return cleared;
}

}  // namespace decode
}  // namespace mrt
