// Times libmrt on one frame set: per-stage means, one-frame latency, and
// throughput with several trackers in flight on one context.
#pragma once

#include "bench_frames.hpp"
#include "bench_results.hpp"
#include "mrt/mrt.h"

namespace mrt::bench {

// Throws std::runtime_error (with mrt_last_error's text) when the library fails.
MrtResult run_mrt_set(mrt_context* ctx, const FrameSet& set, const BenchOptions& options);

}  // namespace mrt::bench
