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
// camera has no frame newer than the frame it gave last (last_used_ns, per
// camera, 0 for none) within tolerance_ns of the reference (it is still on
// its way): every arena frame is made of frames no earlier arena frame used,
// each camera's nearest to the reference among those.
// True when some camera has a frame that arrived after now - stale_ns:
// without one, the arena frame is all black tiles (every camera lost).
bool any_fresh_camera(const std::vector<std::vector<Candidate>>& per_camera,
                      int64_t now_steady_ns, int64_t stale_ns);

// The matcher's thresholds, named once. Free-running cameras tick out of
// phase: of two cameras with period P, each frame of one has a frame of the
// other within P / 2, so the tolerance must exceed half the period the
// cameras really reach (not the one asked for: --frequency 5000 on cameras
// that reach 110 fps), with room for jitter; triggered cameras agree to far
// less.
struct MatchConfig {
  double tolerance_periods = 0.6;     // tolerance = this x the longest measured period
  double unmeasured_tolerance_ms = 15;  // before any period is measured, and no rate known
  double stale_periods = 10;          // a camera is left out after this many periods...
  double min_stale_s = 0.25;          // ...and never sooner than this
  // A camera whose next frame is this many periods overdue (since its
  // newest arrived) is left out of the arena frame the others make
  // (match_frames' late_camera_ns): over one period plus the jitter of arrivals, so that
  // a camera on time is never left out; well under stale_periods, so
  // that a stall of a few frames costs only that camera's tiles.
  double late_camera_periods = 1.5;
};

struct MatchTiming {
  double period_s = 0;  // the longest camera period in use (0: unknown)
  uint64_t tolerance_ns = 0;
  int64_t stale_ns = 0;
  int64_t late_camera_ns = 0;  // 0: unknown period (no camera is left out as late)
};

// A camera's frame period from the intervals between its consecutive
// complete frames (ns): their lower quartile, 0 with fewer than
// `min_count`. A frame lost without the IDs showing it makes an interval of
// two periods, never a shorter one, so the low quartile holds where the
// median of the first few intervals doubled (CameraChannel).
double period_from_intervals(std::vector<uint64_t> intervals_ns, size_t min_count);

// From each camera's measured period (0: not yet measured), else the rate
// it was set to (0: unknown); user_tolerance_ms >= 0 overrides the tolerance.
MatchTiming match_timing(const std::vector<double>& measured_period_s,
                         const std::vector<double>& nominal_period_s, double user_tolerance_ms,
                         const MatchConfig& config = MatchConfig{});

// A camera that misses a frame (a trigger it let pass: aravis' simulator
// does, real cameras do when a trigger comes during their readout; a
// simulator or camera stalled for a few frames) would hold back every
// other camera's frames until it is stale: every robot lost for those
// instants where only its own need be. With late_camera_ns > 0
// (MatchTiming's), when no arena frame can be made of every fresh camera,
// a camera whose newest frame is older than the newest camera's by more
// than the tolerance and arrived late_camera_ns ago or more is left out
// (black tile) and the others make the arena frame.
// retry_at_steady_ns (if given) is set to when a late camera will be left
// out, 0 when none is waited for: the caller wakes then, as no frame
// arrival will wake it.
std::optional<Match> match_frames(const std::vector<std::vector<Candidate>>& per_camera,
                                  uint64_t tolerance_ns, const std::vector<uint64_t>& last_used_ns,
                                  int64_t now_steady_ns, int64_t stale_ns, int64_t late_camera_ns = 0,
                                  int64_t* retry_at_steady_ns = nullptr);

}  // namespace mrt::live
