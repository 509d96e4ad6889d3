// The status line each second and the summary at the end, from the
// cameras' counters and the tracker's frame times.
#pragma once

#include <string>
#include <vector>

#include "camera_channel.hpp"

namespace mrt::live {

// Per camera: its complete frames that went into no arena frame, by why.
struct UnmatchedFrames {
  uint64_t busy = 0;      // superseded while the tracker was busy with the previous arena frame
  uint64_t unpaired = 0;  // superseded while the matcher waited for the other cameras' frames
  uint64_t edges = 0;     // before this camera's first or after its last arena frame
  uint64_t left_out = 0;  // arena frames with this camera's tile black (lost or behind)
  uint64_t total() const { return busy + unpaired + edges; }
};

struct TriggerStats {
  bool on = false;        // --trigger software
  double frequency = 0;
  uint64_t rounds = 0, late = 0;
};

struct TrackerStats {
  uint64_t frames = 0;
  uint64_t black_frames = 0;     // of frames: every camera lost, all tiles black
  std::vector<UnmatchedFrames> unmatched;  // per camera
  double tolerance_ms = 0, period_ms = 0;  // the matcher's, as of the last frame
  std::string clock = "host";    // timestamps matched: host arrival or camera (PTP)
  TriggerStats trigger;
  std::vector<uint64_t> used;    // per camera: its frames that went into arena frames
  std::vector<double> latency_ms;  // since the last status line
  std::vector<double> all_latency_ms;
  double track_ms_sum = 0;
};

class StatusReporter {
 public:
  // at_start: the counters when the session clock started; rates count
  // from there (frames of the set-up before it are no part of them).
  explicit StatusReporter(const std::vector<ChannelCounters>& at_start)
      : last_(at_start), start_(at_start) {}
  // One line: per camera fps, completed/dropped frames, missing/resent
  // packets; tracker fps and latency over the last `interval_s`.
  std::string line(double elapsed_s, double interval_s, const std::vector<ChannelCounters>& now,
                   TrackerStats& tracker);
  std::string summary(double elapsed_s, const std::vector<ChannelCounters>& now,
                      const TrackerStats& tracker) const;

 private:
  std::vector<ChannelCounters> last_, start_;
  uint64_t last_frames_ = 0;
};

}  // namespace mrt::live
