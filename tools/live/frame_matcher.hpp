// Which frame of each camera goes into the next arena frame: the newest
// ones whose timestamps agree within a tolerance.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace mrt::live {

struct Candidate {
  int slot = 0;
  uint64_t timestamp_ns = 0;      // on the clock frames are matched by
  int64_t arrival_steady_ns = 0;  // when it arrived, for staleness
  uint64_t seq = 0;               // identifies the slot's content when pinning
};

struct Match {
  std::vector<Candidate> picks;  // per camera; slot -1: left out (black tile)
  uint64_t reference_ns = 0;
};

// The reference is the newest frame of the camera that lags most; every
// other camera contributes its frame nearest to it. Cameras without frames,
// or whose newest frame arrived before now - stale_ns, are left out so one
// slow camera cannot stall the others. No match (nullopt) when some fresh
// camera has no frame within tolerance_ns of the reference (it is still on
// its way), or its nearest one is not newer than the frame it gave last
// (last_used_ns, per camera, 0 for none): every arena frame is made of
// frames no earlier arena frame used.
std::optional<Match> match_frames(const std::vector<std::vector<Candidate>>& per_camera,
                                  uint64_t tolerance_ns, const std::vector<uint64_t>& last_used_ns,
                                  int64_t now_steady_ns, int64_t stale_ns);

}  // namespace mrt::live
