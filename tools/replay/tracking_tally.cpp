#include "tracking_tally.hpp"

#include <algorithm>
#include <cmath>

namespace mrt::replay {
namespace {

constexpr float kBinPx = 0.05f;
// A fitted radius far beyond any the decoder handles says only "too big":
// such radii share the last bin rather than grow the histogram.
constexpr float kLargestBinnedPx = 2 * MRT_RADIUS_MAX_PX;

}  // namespace

void RadiusHistogram::add(float radius_px) {
  if (!std::isfinite(radius_px) || radius_px <= 0) return;
  const size_t bin = static_cast<size_t>(std::min(radius_px, kLargestBinnedPx) / kBinPx);
  if (bin >= bins_.size()) bins_.resize(bin + 1, 0);
  ++bins_[bin];
  ++count_;
}

float RadiusHistogram::quantile(double q) const {
  if (count_ == 0) return 0;
  // The rank'th smallest radius (0-based), as the nearest-rank quantile.
  const uint64_t rank = static_cast<uint64_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1) + 0.5);
  uint64_t below = 0;
  for (size_t b = 0; b < bins_.size(); ++b) {
    below += bins_[b];
    if (below > rank) return (static_cast<float>(b) + 0.5f) * kBinPx;
  }
  return (static_cast<float>(bins_.size()) - 0.5f) * kBinPx;
}

void TrackingTally::add(const FrameResult& r) {
  ++frames;
  if (r.poses.empty()) ++frames_without_robots;
  if (r.info.flags & MRT_FLAG_RADIUS_UNKNOWN) ++frames_radius_unknown;
  robots += r.poses.size();
  for (const mrt_pose& p : r.poses) {
    unknown_ids += p.id == MRT_ID_UNKNOWN;
    unknown_headings += std::isnan(p.heading);
    if (p.camera >= 0) ++robots_per_camera[p.camera];
    robots_in_overlaps += (p.camera_mask & (p.camera_mask - 1)) != 0;  // two or more bits
  }
  overlap_merged += r.info.overlap_merged;
  id_conflicts += r.info.id_conflicts;
  ids_by_elimination += r.info.ids_by_elimination;
  candidates += r.info.candidates;
  for (int i = 0; i < MRT_REJECT_REASONS; ++i) rejected[i] += r.info.rejected[i];
  for (const mrt_rejection& x : r.rejections) {
    const int reason = static_cast<int>(x.reason);
    if (reason >= 0 && reason < MRT_REJECT_REASONS) rejected_radii[reason].add(x.radius);
  }
  if (tracked_radius_px == 0 && r.info.radius_px > 0) tracked_radius_px = r.info.radius_px;
}

uint64_t TrackingTally::rejected_total() const {
  uint64_t n = 0;
  for (uint64_t c : rejected) n += c;
  return n;
}

std::string format_tally(const TrackingTally& t) {
  std::string s = "robots: " + std::to_string(t.robots) + " found in " + std::to_string(t.frames) +
                  (t.frames == 1 ? " frame" : " frames") + " (" + std::to_string(t.frames_without_robots) +
                  " without robots), " + std::to_string(t.unknown_ids) + " with unknown ID" +
                  (t.id_conflicts ? " (" + std::to_string(t.id_conflicts) + " read as another robot's)" : std::string()) +
                  (t.ids_by_elimination ? ", " + std::to_string(t.ids_by_elimination) +
                                              " by elimination (the other IDs their cells allow are other robots')"
                                        : std::string()) +
                  ", " +
                  std::to_string(t.unknown_headings) + " with unknown heading\n";
  if (!t.robots_per_camera.empty()) {
    s += "cameras (robots reported in its pixels):";
    for (const auto& [camera, n] : t.robots_per_camera)
      s += " " + std::to_string(camera) + ": " + std::to_string(n) + ",";
    s += " " + std::to_string(t.robots_in_overlaps) + " robots seen by two or more cameras, " +
         std::to_string(t.overlap_merged) + " duplicate sightings merged into them\n";
  }
  std::vector<int> order;
  for (int i = 0; i < MRT_REJECT_REASONS; ++i)
    if (t.rejected[i]) order.push_back(i);
  // Most frequent first; equal counts keep the enum's order.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return t.rejected[a] > t.rejected[b]; });
  s += "rejected clusters:";
  if (order.empty()) s += " none";
  for (size_t k = 0; k < order.size(); ++k)
    s += std::string(k ? ", " : " ") + std::to_string(t.rejected[order[k]]) + " " +
         mrt_reject_reason_name(static_cast<mrt_reject_reason>(order[k]));
  return s + "\n";
}

}  // namespace mrt::replay
