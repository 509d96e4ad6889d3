// The replay itself: reader thread -> tracking -> output thread, in order.
#pragma once

#include <cstdio>

#include "replay_options.hpp"

namespace mrt::replay {

// Returns the exit status: 0 on success, 1 after printing one error line
// ("mrt-replay: error: ...") to err.
int run_replay(const ReplayOptions& options, FILE* err);

}  // namespace mrt::replay
