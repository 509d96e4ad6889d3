// Progress on stderr while replaying (frames, fps, ETA) and the summary at
// the end (fps and mean per-stage times from mrt_tracker_timings).
#pragma once

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "mrt/mrt.h"

namespace mrt::replay {

// "120/400 frames  35.2 fps  ETA 8 s"; total unknown -> no ETA.
std::string format_progress(size_t done, std::optional<size_t> total, double elapsed_s);

// Sums of the per-stage times, for the means in the summary.
struct StageTotals {
  size_t frames = 0;
  mrt_timings sum{};
  void add(const mrt_timings& t);
};

std::string format_summary(const StageTotals& totals, double elapsed_s);

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  // live: redraw one line with '\r' (a terminal); otherwise a plain line
  // every ~2 s so logs stay readable.
  Progress(FILE* out, bool live, bool quiet, std::optional<size_t> total);

  void frame_done(const mrt_timings& t);
  // Ends the live line and prints the summary.
  void finish();
  double elapsed_s() const;
  const StageTotals& totals() const { return totals_; }

 private:
  FILE* out_;
  bool live_, quiet_;
  std::optional<size_t> total_;
  StageTotals totals_;
  Clock::time_point start_, last_print_;
  bool printed_live_ = false;
};

}  // namespace mrt::replay
