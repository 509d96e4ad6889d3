// The status line each second and the summary at the end, from the
// cameras' counters and the tracker's frame times.
#pragma once

#include <string>
#include <vector>

#include "camera_channel.hpp"

namespace mrt::live {

struct TrackerStats {
  uint64_t frames = 0;
  std::vector<uint64_t> used;    // per camera: its frames that went into arena frames
  std::vector<double> latency_ms;  // since the last status line
  std::vector<double> all_latency_ms;
  double track_ms_sum = 0;
};

class StatusReporter {
 public:
  explicit StatusReporter(size_t cameras) : last_(cameras) {}
  // One line: per camera fps, completed/dropped frames, missing/resent
  // packets; tracker fps and latency over the last `interval_s`.
  std::string line(double elapsed_s, double interval_s, const std::vector<ChannelCounters>& now,
                   TrackerStats& tracker);
  std::string summary(double elapsed_s, const std::vector<ChannelCounters>& now,
                      const TrackerStats& tracker) const;

 private:
  std::vector<ChannelCounters> last_;
  uint64_t last_frames_ = 0;
};

}  // namespace mrt::live
