#include "decode/cluster_split.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unordered_map>
#include <tuple>

namespace mrt {
namespace decode {

namespace {

// Candidates bucketed by coarse cell, so that the members of a box are found
// without scanning the whole list (clutter frames have 100k+ candidates).
class CandidateIndex {
 public:
  CandidateIndex(const std::vector<Candidate>& c, int cell) : c_(c), cell_(std::max(cell, 1)) {
    for (const auto& k : c) {
      cols_ = std::max(cols_, k.x / cell_ + 1);
      rows_ = std::max(rows_, k.y / cell_ + 1);
    }
    start_.assign(size_t(cols_) * rows_ + 1, 0);
    for (const auto& k : c) ++start_[bucket(k) + 1];
    for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    order_.resize(c.size());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t i = 0; i < c.size(); ++i) order_[fill[bucket(c[i])]++] = i;
  }

  // Members of colour `color` inside the grid box with score >= min_score.
  void query(const Cluster& box, int min_score, std::vector<Candidate>& out) const {
    out.clear();
    for (int cy = box.grid_y0 / cell_; cy <= box.grid_y1 / cell_ && cy < rows_; ++cy)
      for (int cx = box.grid_x0 / cell_; cx <= box.grid_x1 / cell_ && cx < cols_; ++cx) {
        const size_t b = size_t(cy) * cols_ + cx;
        for (uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
          const Candidate& k = c_[order_[i]];
          if (k.color == box.color && k.score >= min_score && k.x >= box.grid_x0 && k.x <= box.grid_x1 &&
              k.y >= box.grid_y0 && k.y <= box.grid_y1)
            out.push_back(k);
        }
      }
  }

 private:
  size_t bucket(const Candidate& k) const { return size_t(k.y / cell_) * cols_ + k.x / cell_; }
  const std::vector<Candidate>& c_;
  int cell_;
  int cols_ = 0, rows_ = 0;
  std::vector<uint32_t> start_, order_;
};

// An orphaned part with fewer candidates than this is the trail between
// rings, not a robot.
constexpr int kMinOrphanSupport = 3;
// Orphans are looked for in parts no wider than this many robots.
constexpr float kOrphanChainExtent = 8;

// Whether a cluster whose members all score >= threshold is wider than one
// robot can be and still has weaker members to shed.
bool needs_split(const Cluster& c, int threshold, int scale, float max_extent_px) {
  const int extent = std::max(c.grid_x1 - c.grid_x0, c.grid_y1 - c.grid_y0) * scale;
  return extent > max_extent_px && threshold < c.max_score;
}

// Grid distance below which candidates link (cluster_candidates' rule).
int max_link_of(int scale, float link_distance_px) {
  if (!(std::isfinite(link_distance_px) && link_distance_px > 0.0f)) return -1;
  return static_cast<int>(std::min(std::ceil(static_cast<double>(link_distance_px) / scale) - 1.0, 65535.0));
}

// The candidates of `part`'s box below `min_score` that link to none of
// `kept`: a robot whose votes all lie below the level at which its
// stronger neighbours came apart, with the trail to them. Cells of side
// max_link + 1 make "links to a kept member" a 3 x 3 lookup.
void orphans_of(const std::vector<Candidate>& kept, const std::vector<Candidate>& all, const Cluster& part,
                int min_score, int max_link, std::vector<Candidate>& out) {
  out.clear();
  if (max_link < 0) return;
  const int side = max_link + 1;
  auto key = [](int cx, int cy) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(cx)) << 32) | static_cast<uint32_t>(cy);
  };
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells;
  for (uint32_t i = 0; i < kept.size(); ++i) cells[key(kept[i].x / side, kept[i].y / side)].push_back(i);
  for (const Candidate& k : all) {
    if (k.score >= min_score || k.x < part.grid_x0 || k.x > part.grid_x1 || k.y < part.grid_y0 || k.y > part.grid_y1)
      continue;
    const int cx = k.x / side, cy = k.y / side;
    bool linked = false;
    for (int dy = -1; dy <= 1 && !linked; ++dy)
      for (int dx = -1; dx <= 1 && !linked; ++dx) {
        const auto it = cells.find(key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (uint32_t j : it->second)
          if (std::abs(kept[j].x - k.x) <= max_link && std::abs(kept[j].y - k.y) <= max_link) {
            linked = true;
            break;
          }
      }
    if (!linked) out.push_back(k);
  }
}

// Whether a candidate of `members` scoring exactly `weakest` links to none
// of `kept`. An orphan robot is kept only as a cluster whose best score is
// `weakest` (split_cluster), so it holds such a candidate: without one, no
// orphan is kept and the search for them can be skipped (most levels drop
// only the fringe of the kept votes). A few dropped candidates against the
// kept ones, pair by pair, cost less than the cells orphans_of builds.
bool drops_unlinked(const std::vector<Candidate>& members, const std::vector<Candidate>& kept, int weakest,
                    int max_link) {
  if (max_link < 0) return false;
  for (const Candidate& d : members) {
    if (d.score != weakest) continue;
    bool linked = false;
    for (const Candidate& k : kept)
      if (std::abs(k.x - d.x) <= max_link && std::abs(k.y - d.y) <= max_link) {
        linked = true;
        break;
      }
    if (!linked) return true;
  }
  return false;
}

// The median of the candidates' scores (a histogram of the byte).
int median_score(const std::vector<Candidate>& c) {
  int hist[256] = {};
  for (const Candidate& k : c) ++hist[k.score];
  size_t cum = 0;
  for (int b = 0; b < 256; ++b) {
    cum += static_cast<size_t>(hist[b]);
    if (2 * cum >= c.size()) return b;
  }
  return 255;
}

// One too-wide cluster taken apart level by level; its parts go to `out`.
void split_cluster(const Cluster& wide, const CandidateIndex& index, int scale, float link_distance_px,
                   float max_extent_px, std::vector<Cluster>& out) {
  struct Pending {
    Cluster c;
    int threshold;  // the members all have score >= threshold
  };
  std::vector<Pending> work{{wide, 0}};
  std::vector<Candidate> all, members, kept, orphans;
  const int max_link = max_link_of(scale, link_distance_px);
  while (!work.empty()) {
    Pending p = work.back();
    work.pop_back();
    if (!needs_split(p.c, p.threshold, scale, max_extent_px)) {
      out.push_back(p.c);
      continue;
    }
    // Raise the threshold past the weakest score present, so each level
    // removes at least one candidate and the loop ends.
    index.query(p.c, p.threshold, members);
    int weakest = 255;
    for (const auto& k : members) weakest = std::min<int>(weakest, k.score);
    int next = std::max(p.threshold, weakest) + 1;
    // A flood (a floor the colour mask takes, wider than a chain of robots)
    // drops to its median score at once: its robots' votes stand above the
    // floor's, and level by level a 250 k flood took 100 ms.
    const int extent = std::max(p.c.grid_x1 - p.c.grid_x0, p.c.grid_y1 - p.c.grid_y0) * scale;
    const bool flood = extent > kOrphanChainExtent * max_extent_px;
    if (flood) next = std::max(next, median_score(members));
    kept.clear();
    for (const auto& k : members)
      if (k.score >= next) kept.push_back(k);
    for (const Cluster& c : cluster_candidates(kept, scale, link_distance_px)) work.push_back({c, next});
    // A weaker robot between two stronger ones can lose its last votes at
    // the level that parts them: it is kept as the cluster of its own votes,
    // found where they were dropped (a robot's best score is dropped once).
    // (Looked for in chains of a few robots: a flood of floor votes comes
    // apart level by level into thousands of parts, none a lost robot.)
    orphans.clear();
    if (!flood && drops_unlinked(members, kept, weakest, max_link)) {
      index.query(p.c, 0, all);
      orphans_of(kept, all, p.c, next, max_link, orphans);
    }
    for (const Cluster& c : cluster_candidates(orphans, scale, link_distance_px))
      if (c.support >= kMinOrphanSupport && c.max_score == weakest) out.push_back(c);
  }
}

}  // namespace

std::vector<Cluster> cluster_and_split(const std::vector<Candidate>& candidates, int scale,
                                       float link_distance_px, float max_extent_px, WorkerPool* pool) {
  scale = std::max(scale, 1);
  std::vector<Cluster> out, wide;
  for (const Cluster& c : cluster_candidates(candidates, scale, link_distance_px))
    (needs_split(c, 0, scale, max_extent_px) ? wide : out).push_back(c);
  if (!wide.empty()) {
    // Built only when a cluster must be split: most frames have none.
    const CandidateIndex index(candidates, std::max(1, int(max_extent_px / scale)));
    // Each wide cluster splits on its own: in parallel where a pool is given
    // (touching pairs are a quarter of an arena's robots).
    std::vector<std::vector<Cluster>> parts(wide.size());
    auto split_one = [&](size_t i) {
      split_cluster(wide[i], index, scale, link_distance_px, max_extent_px, parts[i]);
    };
    if (pool)
      pool->run(wide.size(), split_one);
    else
      for (size_t i = 0; i < wide.size(); ++i) split_one(i);
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  }
  std::sort(out.begin(), out.end(), [](const Cluster& a, const Cluster& b) {
    return std::tie(a.color, a.y, a.x, a.support) < std::tie(b.color, b.y, b.x, b.support);
  });
  return out;
}

}  // namespace decode
}  // namespace mrt
