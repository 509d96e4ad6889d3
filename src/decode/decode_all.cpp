#include "decode/decode_all.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <tuple>

#include "decode/duplicate_filter.hpp"
#include "decode/id_elimination.hpp"

namespace mrt {
namespace decode {

void count_id_outcomes(FrameDecode& frame) {
  frame.unknown_ids = frame.unknown_headings = frame.id_conflicts = frame.ids_by_elimination = 0;
  for (const DecodedPose& p : frame.poses) {
    frame.unknown_ids += p.id < 0;
    frame.unknown_headings += std::isnan(p.heading);
    frame.id_conflicts += p.id_conflict && p.id < 0;
    frame.ids_by_elimination += p.id_by_elimination;
  }
}

FrameDecode decode_all(const MosaicSource& src, const DecoderConfig& cfg, const std::vector<Cluster>& clusters,
                       WorkerPool& pool) {
  const size_t n = clusters.size();
  std::vector<DecodedPose> slots(n);
  std::vector<Rejection> why(n);
  std::vector<char> ok(n, 0);
  // Each cluster writes only its own slot, so the result is the same for
  // any thread count.
  pool.run(n, [&](size_t i) {
    DecodeDiagnostics diag;
    ok[i] = decode_pose(src, cfg, clusters[i], slots[i], &diag);
    if (!ok[i])
      why[i] = Rejection{static_cast<float>(diag.x), static_cast<float>(diag.y), static_cast<float>(diag.radius),
                         diag.reason, clusters[i].color};
  });

  FrameDecode out;
  out.poses.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    if (ok[i]) {
      out.poses.push_back(slots[i]);
      continue;
    }
    out.rejections.push_back(why[i]);
    ++out.rejected[why[i].reason];
  }
  std::vector<DecodedPose> twice;
  remove_duplicates(out.poses, cfg.radius_px, &twice);
  for (const DecodedPose& p : twice) {
    out.rejections.push_back(Rejection{p.x, p.y, p.radius, MRT_REJECT_DUPLICATE, p.color == MRT_COLOR_BLUE ? 1 : 0});
    ++out.rejected[MRT_REJECT_DUPLICATE];
  }
  if (cfg.unique_ids) {
    resolve_id_conflicts(out.poses);
    assign_ids_by_elimination(out.poses, cfg.thresholds);
  }
  std::sort(out.poses.begin(), out.poses.end(), [](const DecodedPose& a, const DecodedPose& b) {
    return std::tie(a.id, a.x, a.y, a.heading) < std::tie(b.id, b.x, b.y, b.heading);
  });
  count_id_outcomes(out);
  return out;
}

FrameDecode decode_all(const MosaicSource& src, const DecoderConfig& cfg, const std::vector<Cluster>& clusters,
                       int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  WorkerPool pool(static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(clusters.size(), 1))));
  return decode_all(src, cfg, clusters, pool);
}

}  // namespace decode
}  // namespace mrt
