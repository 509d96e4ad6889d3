// Decodes every cluster of a frame across threads.
#ifndef MRT_DECODE_DECODE_ALL_HPP
#define MRT_DECODE_DECODE_ALL_HPP

#include <cstdint>
#include <vector>

#include "decode/clustering.hpp"
#include "decode/mosaic_source.hpp"
#include "decode/pose_decoder.hpp"
#include "decode/worker_pool.hpp"

namespace mrt {
namespace decode {

// A cluster that did not become a robot, and why.
struct Rejection {
  float x = 0, y = 0;  // frame px: where the ring was fitted, else the cluster
  float radius = 0;    // fitted ring radius, 0 when none was fitted
  mrt_reject_reason reason = MRT_REJECT_OTHER;
  int color = 0;
};

struct FrameDecode {
  std::vector<DecodedPose> poses;        // sorted by (id, x, y)
  std::vector<Rejection> rejections;     // in cluster order, duplicates last
  uint32_t rejected[MRT_REJECT_REASONS] = {};
  uint32_t unknown_ids = 0, unknown_headings = 0;  // among poses
  uint32_t id_conflicts = 0;                       // of unknown_ids: read as an ID another robot held too
  uint32_t ids_by_elimination = 0;                 // IDs given because the others the cells allow are held
};

// Sets unknown_ids, unknown_headings, id_conflicts (poses whose read ID a
// conflict took and that stayed unknown) and ids_by_elimination from
// frame.poses: called by decode_all, and again by whoever drops poses after
// it (max_robots), so the counts are always of the poses that remain.
void count_id_outcomes(FrameDecode& frame);

// Decodes each cluster (threads: 0 = hardware concurrency), drops clusters
// that are not markers and duplicates (closer than 0.5 R). The result does
// not depend on the thread count.
FrameDecode decode_all(const MosaicSource& src, const DecoderConfig& cfg, const std::vector<Cluster>& clusters,
                       WorkerPool& pool);

// The same on a pool of `threads` made for this call (tests, one-off use).
FrameDecode decode_all(const MosaicSource& src, const DecoderConfig& cfg, const std::vector<Cluster>& clusters,
                       int threads);

}  // namespace decode
}  // namespace mrt

#endif
