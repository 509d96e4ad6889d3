// The live session: cameras -> matched arena frames -> tracker -> poses,
// recording and publishing, until Ctrl-C or --duration.
#pragma once

#include <atomic>

#include "live_options.hpp"

namespace mrt::live {

// Returns the exit status (0 clean stop, 1 failure after one error line on
// stderr). `stop` is set by the signal handler.
int run_live(const LiveOptions& options, const std::atomic<bool>& stop);

}  // namespace mrt::live
