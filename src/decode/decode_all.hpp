// Decodes every cluster of a frame across threads.
#ifndef MRT_DECODE_DECODE_ALL_HPP
#define MRT_DECODE_DECODE_ALL_HPP

#include <vector>

#include "decode/clustering.hpp"
#include "decode/mosaic_source.hpp"
#include "decode/pose_decoder.hpp"
#include "decode/worker_pool.hpp"

namespace mrt {
namespace decode {

// Decodes each cluster (threads: 0 = hardware concurrency), drops clusters
// that are not markers and duplicates (closer than 0.5 R). The result is
// sorted by (id, x, y) and does not depend on the thread count.
std::vector<DecodedPose> decode_all(const MosaicSource& src, const DecoderConfig& cfg,
                                    const std::vector<Cluster>& clusters, WorkerPool& pool);

// The same on a pool of `threads` made for this call (tests, one-off use).
std::vector<DecodedPose> decode_all(const MosaicSource& src, const DecoderConfig& cfg,
                                    const std::vector<Cluster>& clusters, int threads);

}  // namespace decode
}  // namespace mrt

#endif
