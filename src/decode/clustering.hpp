// Graph clustering of detector centre candidates (REFERENCE.md step 7): two
// candidates of one colour link when their Chebyshev distance is below the
// linking distance, links chain transitively, and each connected component
// is one cluster, reported at its score-weighted mean.
#ifndef MRT_DECODE_CLUSTERING_HPP
#define MRT_DECODE_CLUSTERING_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrt {
namespace decode {

// One centre candidate in detection-grid pixels.
struct Candidate {
  uint16_t x, y;
  uint8_t score;
  uint8_t color;
};

// A connected component, in full-resolution pixels.
struct Cluster {
  float x, y;     // score-weighted mean (plain mean when all scores are 0)
  int color;
  int support;    // number of candidates
  int score_sum;
  // Bounding box of the members in detection-grid pixels, and their best
  // score: what split_wide_clusters needs to take a chain apart.
  int grid_x0 = 0, grid_y0 = 0, grid_x1 = 0, grid_y1 = 0;
  int max_score = 0;
};

// `scale` maps grid -> full resolution (x_full = x * scale; 1 or 2, values
// < 1 are taken as 1). `link_distance_px` is in full-resolution pixels; two
// candidates link when max(|dx|, |dy|) * scale < link_distance_px.
// Expected O(n): grid hashing and union-find. The result depends only on the
// set of candidates, not their order, and is sorted by (color, y, x).
// The work one call did, counted where `work` is given (tests bound it
// against the promise above instead of timing it): slots looked at in the
// cell hash table, cell pairs examined, and candidate pairs compared.
struct ClusterWork {
  uint64_t hash_lookups = 0, hash_probes = 0, cell_pairs = 0, candidate_pairs = 0;
};

std::vector<Cluster> cluster_candidates(const Candidate* candidates, size_t count, int scale,
                                        float link_distance_px, ClusterWork* work = nullptr);

inline std::vector<Cluster> cluster_candidates(const std::vector<Candidate>& candidates,
                                               int scale, float link_distance_px,
                                               ClusterWork* work = nullptr) {
  return cluster_candidates(candidates.data(), candidates.size(), scale, link_distance_px, work);
}

}  // namespace decode
}  // namespace mrt

#endif
