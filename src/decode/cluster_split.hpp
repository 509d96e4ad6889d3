// Takes apart clusters that chain several robots together.
//
// Touching markers (centres 2 R apart) can be joined by a trail of weak
// candidates between their rings, and single linkage then makes one cluster
// of two robots whose mean lies on neither. A cluster wider than one
// marker's candidate cloud can be is such a chain: its members are
// re-clustered at a raised vote threshold, level by level, until every part
// is narrow enough or the threshold reaches the part's best score.
#ifndef MRT_DECODE_CLUSTER_SPLIT_HPP
#define MRT_DECODE_CLUSTER_SPLIT_HPP

#include <vector>

#include "decode/clustering.hpp"
#include "decode/worker_pool.hpp"

namespace mrt {
namespace decode {

// cluster_candidates(), then the splitting above. max_extent_px is the
// widest bounding box (full-res px, Chebyshev) one robot's cluster may have.
// With a pool, the wide clusters are split in parallel on it; the result is
// the same either way (sorted by colour, then position).
std::vector<Cluster> cluster_and_split(const std::vector<Candidate>& candidates, int scale,
                                       float link_distance_px, float max_extent_px,
                                       WorkerPool* pool = nullptr);

}  // namespace decode
}  // namespace mrt

#endif
