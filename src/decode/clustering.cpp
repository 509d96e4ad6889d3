#include "decode/clustering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

// Open-addressing map from a cell key to a dense cell index. Keys never equal
// kEmpty because the colour byte sits in bits 32..39 and bits 40..63 stay 0.
class CellTable {
 public:
  static constexpr uint64_t kEmpty = ~0ull;

  // Over the caller's storage (kept between calls: split_cluster clusters
  // each level of a touching pair anew, and allocations were most of that).
  CellTable(size_t expected, std::vector<uint64_t>& keys, std::vector<uint32_t>& values)
      : keys_(keys), values_(values) {
    size_t cap = 16;
    while (cap < 2 * expected) cap <<= 1;
    keys_.assign(cap, kEmpty);
    values_.resize(cap);
    mask_ = cap - 1;
  }

  // Index of `key`, inserting `next` when absent; sets `inserted`.
  uint32_t find_or_insert(uint64_t key, uint32_t next, bool& inserted) {
    ++lookups;
    for (size_t i = slot(key);; i = (i + 1) & mask_) {
      ++probes;
      if (keys_[i] == key) {
        inserted = false;
        return values_[i];
      }
      if (keys_[i] == kEmpty) {
        keys_[i] = key;
        values_[i] = next;
        inserted = true;
        return next;
      }
    }
  }

  // Index of `key`, or -1.
  int64_t find(uint64_t key) const {
    ++lookups;
    for (size_t i = slot(key);; i = (i + 1) & mask_) {
      ++probes;
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) return -1;
    }
  }

  // Counted for ClusterWork.
  mutable uint64_t lookups = 0, probes = 0;

 private:
  size_t slot(uint64_t key) const {
    // splitmix64 finaliser: neighbouring cells must not land in neighbouring slots.
    key ^= key >> 30;
    key *= 0xbf58476d1ce4e5b9ull;
    key ^= key >> 27;
    key *= 0x94d049bb133111ebull;
    key ^= key >> 31;
    return static_cast<size_t>(key) & mask_;
  }

  std::vector<uint64_t>& keys_;
  std::vector<uint32_t>& values_;
  size_t mask_ = 0;
};

uint64_t cell_key(uint32_t cx, uint32_t cy, uint32_t color) {
  return (static_cast<uint64_t>(color) << 32) | (static_cast<uint64_t>(cy) << 16) | cx;
}

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void unite(std::vector<uint32_t>& parent, uint32_t a, uint32_t b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  // The smaller index becomes the root so the forest does not depend on
  // which side of a link was seen first.
  if (a < b) parent[b] = a;
  else if (b < a) parent[a] = b;
}

struct Box {
  int x0 = 65536, y0 = 65536, x1 = -1, y1 = -1;
};

// Integer sums keep the means exact, hence independent of input order.
struct ClusterSums {
  int64_t wx = 0, wy = 0, x = 0, y = 0, w = 0, n = 0;
  int color = 0;
  int x0 = 65535, y0 = 65535, x1 = 0, y1 = 0, max_score = 0;
};

// One thread's working storage of cluster_candidates, kept from call to
// call; every vector is sized (and where read before written, filled)
// anew by each call.
struct ClusterScratch {
  std::vector<uint32_t> cell_of, start, order, fill, parent, table_values;
  std::vector<uint64_t> cell_keys, table_keys;
  std::vector<Box> box;
  std::vector<int64_t> slot_of_root;
  std::vector<ClusterSums> sums;
};

int box_gap(const Box& a, const Box& b) {
  const int gx = std::max({0, a.x0 - b.x1, b.x0 - a.x1});
  const int gy = std::max({0, a.y0 - b.y1, b.y0 - a.y1});
  return std::max(gx, gy);
}

}  // namespace

std::vector<Cluster> cluster_candidates(const Candidate* cand, size_t n, int scale,
                                        float link_distance_px, ClusterWork* work) {
  std::vector<Cluster> out;
  if (!cand || n == 0) return out;
  scale = std::max(scale, 1);

  // Largest integer grid distance that still links: D * scale < d.
  int max_link = -1;
  if (std::isfinite(link_distance_px) && link_distance_px > 0.0f) {
    const double q = static_cast<double>(link_distance_px) / scale;
    max_link = static_cast<int>(std::min(std::ceil(q) - 1.0, 65535.0));
  }
  // Cells of side max_link + 1: any two candidates in one cell link, and
  // every link joins the same or 8-adjacent cells.
  const int side = max_link >= 0 ? max_link + 1 : 1;

  // Cell of each candidate; with no linking at all every candidate is its own cell.
  ClusterScratch& scratch = thread_buffers<ClusterScratch>();
  std::vector<uint32_t>& cell_of = scratch.cell_of;
  cell_of.resize(n);
  uint32_t cells = 0;
  std::vector<uint64_t>& cell_keys = scratch.cell_keys;
  cell_keys.clear();
  CellTable table(max_link >= 0 ? n : 0, scratch.table_keys, scratch.table_values);
  if (max_link >= 0) {
    for (size_t i = 0; i < n; ++i) {
      bool inserted = false;
      const uint64_t key = cell_key(cand[i].x / side, cand[i].y / side, cand[i].color);
      cell_of[i] = table.find_or_insert(key, cells, inserted);
      if (inserted) {
        cell_keys.push_back(key);
        ++cells;
      }
    }
  } else {
    std::iota(cell_of.begin(), cell_of.end(), 0u);
    cells = static_cast<uint32_t>(n);
  }

  // Counting sort of candidates by cell, and each cell's bounding box.
  std::vector<uint32_t>& start = scratch.start;
  start.assign(cells + 1, 0);
  for (size_t i = 0; i < n; ++i) ++start[cell_of[i] + 1];
  for (uint32_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  std::vector<uint32_t>& order = scratch.order;
  order.resize(n);
  {
    std::vector<uint32_t>& fill = scratch.fill;
    fill.assign(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = static_cast<uint32_t>(i);
  }
  std::vector<Box>& box = scratch.box;
  box.assign(cells, Box{});
  for (size_t i = 0; i < n; ++i) {
    Box& b = box[cell_of[i]];
    b.x0 = std::min<int>(b.x0, cand[i].x);
    b.x1 = std::max<int>(b.x1, cand[i].x);
    b.y0 = std::min<int>(b.y0, cand[i].y);
    b.y1 = std::max<int>(b.y1, cand[i].y);
  }

  std::vector<uint32_t>& parent = scratch.parent;
  parent.resize(cells);
  std::iota(parent.begin(), parent.end(), 0u);
  uint64_t cell_pairs = 0, candidate_pairs = 0;
  if (max_link >= 0) {
    // Half of the 8-neighbourhood: each adjacent pair of cells is seen once.
    static const int kNeighbours[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (uint32_t c = 0; c < cells; ++c) {
      const uint64_t key = cell_keys[c];
      const int cx = static_cast<int>(key & 0xffff), cy = static_cast<int>((key >> 16) & 0xffff);
      const uint32_t color = static_cast<uint32_t>(key >> 32);
      for (const auto& d : kNeighbours) {
        const int nx = cx + d[0], ny = cy + d[1];
        if (nx < 0 || ny < 0 || nx > 0xffff || ny > 0xffff) continue;
        const int64_t other = table.find(cell_key(nx, ny, color));
        if (other < 0) continue;
        const uint32_t o = static_cast<uint32_t>(other);
        if (find_root(parent, c) == find_root(parent, o)) continue;
        if (box_gap(box[c], box[o]) > max_link) continue;
        ++cell_pairs;
        // One linking pair is enough: each cell is already one component.
        bool linked = false;
        for (uint32_t a = start[c]; a < start[c + 1] && !linked; ++a) {
          const Candidate& p = cand[order[a]];
          for (uint32_t b = start[o]; b < start[o + 1]; ++b) {
            const Candidate& q = cand[order[b]];
            ++candidate_pairs;
            if (std::abs(p.x - q.x) <= max_link && std::abs(p.y - q.y) <= max_link) {
              linked = true;
              break;
            }
          }
        }
        if (linked) unite(parent, c, o);
      }
    }
  }
  if (work) *work = {table.lookups, table.probes, cell_pairs, candidate_pairs};

  std::vector<int64_t>& slot_of_root = scratch.slot_of_root;
  slot_of_root.assign(cells, -1);
  std::vector<ClusterSums>& acc = scratch.sums;
  acc.clear();
  for (size_t i = 0; i < n; ++i) {
    const uint32_t r = find_root(parent, cell_of[i]);
    if (slot_of_root[r] < 0) {
      slot_of_root[r] = static_cast<int64_t>(acc.size());
      acc.emplace_back();
      acc.back().color = cand[i].color;
    }
    ClusterSums& a = acc[slot_of_root[r]];
    a.wx += static_cast<int64_t>(cand[i].score) * cand[i].x;
    a.wy += static_cast<int64_t>(cand[i].score) * cand[i].y;
    a.x += cand[i].x;
    a.y += cand[i].y;
    a.w += cand[i].score;
    ++a.n;
    a.x0 = std::min<int>(a.x0, cand[i].x);
    a.x1 = std::max<int>(a.x1, cand[i].x);
    a.y0 = std::min<int>(a.y0, cand[i].y);
    a.y1 = std::max<int>(a.y1, cand[i].y);
    a.max_score = std::max<int>(a.max_score, cand[i].score);
  }
  out.reserve(acc.size());
  for (const ClusterSums& a : acc) {
    Cluster c;
    const bool weighted = a.w > 0;
    const double denom = static_cast<double>(weighted ? a.w : a.n);
    c.x = static_cast<float>(static_cast<double>(weighted ? a.wx : a.x) / denom * scale);
    c.y = static_cast<float>(static_cast<double>(weighted ? a.wy : a.y) / denom * scale);
    c.color = a.color;
    c.support = static_cast<int>(std::min<int64_t>(a.n, INT32_MAX));
    c.score_sum = static_cast<int>(std::min<int64_t>(a.w, INT32_MAX));
    c.grid_x0 = a.x0;
    c.grid_y0 = a.y0;
    c.grid_x1 = a.x1;
    c.grid_y1 = a.y1;
    c.max_score = a.max_score;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Cluster& a, const Cluster& b) {
    return std::tie(a.color, a.y, a.x, a.support, a.score_sum) <
           std::tie(b.color, b.y, b.x, b.support, b.score_sum);
  });
  return out;
}

}  // namespace decode
}  // namespace mrt
