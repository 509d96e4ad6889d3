// What the tracker found and rejected over a whole replay, for the summary
// on stderr and for naming the likely cause when frames came out empty.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "frame_result.hpp"
#include "mrt/mrt.h"

namespace mrt::replay {

// Fitted radii in bins of 1/20 px: quantiles of any number of clusters in
// bounded memory, far finer than a radius worth suggesting.
class RadiusHistogram {
 public:
  void add(float radius_px);  // 0 (no ring fitted) and non-finite values are not radii: ignored
  uint64_t count() const { return count_; }
  // The radius below which a fraction q (0..1) of the added ones lie; 0 when empty.
  float quantile(double q) const;

 private:
  std::vector<uint64_t> bins_;  // grows to the largest radius added
  uint64_t count_ = 0;
};

struct TrackingTally {
  size_t frames = 0;
  size_t frames_without_robots = 0;
  size_t frames_radius_unknown = 0;  // --radius 0 and no ring seen yet to measure it from
  uint64_t robots = 0, unknown_ids = 0, unknown_headings = 0;
  uint64_t id_conflicts = 0;  // of unknown_ids: an ID another robot of the frame was read as too
  uint64_t ids_by_elimination = 0;  // IDs given because every other the cells allow was another robot's
  uint64_t candidates = 0;
  uint64_t rejected[MRT_REJECT_REASONS] = {};
  RadiusHistogram rejected_radii[MRT_REJECT_REASONS];  // fitted radii of the rejected clusters
  float tracked_radius_px = 0;  // the first known radius the frames were tracked with
  // --calibration: robots reported in each camera's pixels (by camera id),
  // robots seen by two or more cameras, and the sightings merged into them.
  std::map<int, uint64_t> robots_per_camera;
  uint64_t robots_in_overlaps = 0;
  uint64_t overlap_merged = 0;

  void add(const FrameResult& r);
  uint64_t rejected_total() const;
};

// "robots: 60 found in 4 frames (1 without robots), 2 with unknown ID, 1 with
// unknown heading\nrejected clusters: 12 radius out of range, 3 no ring\n":
// reasons most frequent first.
std::string format_tally(const TrackingTally& t);

}  // namespace mrt::replay
