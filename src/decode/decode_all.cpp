#include "decode/decode_all.hpp"

#include <algorithm>
#include <thread>
#include <tuple>

#include "decode/duplicate_filter.hpp"

namespace mrt {
namespace decode {

std::vector<DecodedPose> decode_all(const MosaicSource& src, const DecoderConfig& cfg,
                                    const std::vector<Cluster>& clusters, WorkerPool& pool) {
  const size_t n = clusters.size();
  std::vector<DecodedPose> slots(n);
  std::vector<char> ok(n, 0);
  // Each cluster writes only its own slot, so the result is the same for
  // any thread count.
  pool.run(n, [&](size_t i) { ok[i] = decode_pose(src, cfg, clusters[i], slots[i]); });

  std::vector<DecodedPose> poses;
  poses.reserve(n);
  for (size_t i = 0; i < n; ++i)
    if (ok[i]) poses.push_back(slots[i]);
  remove_duplicates(poses, cfg.radius_px);
  std::sort(poses.begin(), poses.end(), [](const DecodedPose& a, const DecodedPose& b) {
    return std::tie(a.id, a.x, a.y, a.heading) < std::tie(b.id, b.x, b.y, b.heading);
  });
  return poses;
}

std::vector<DecodedPose> decode_all(const MosaicSource& src, const DecoderConfig& cfg,
                                    const std::vector<Cluster>& clusters, int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  WorkerPool pool(static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(clusters.size(), 1))));
  return decode_all(src, cfg, clusters, pool);
}

}  // namespace decode
}  // namespace mrt
