// The one line of the summary that says why frames came out empty or mostly
// rejected, read from the rejection counts and fitted radii of a replay.
#pragma once

#include <string>

#include "mrt/mrt.h"
#include "tracking_tally.hpp"

namespace mrt::replay {

// "" when most frames have robots and fewer marker-like clusters (a ring
// was fitted, the inside failed) were rejected than robots found. Else
// the likely cause and what to try, in terms of mrt-replay's options:
//   most rings were rejected as "radius out of range": fitted radii
//   14.9..15.8 px (median 15.3) against the range 10.4..15.6 px from
//   --radius 13: try --radius 15
// `requested` holds the tracker options as given (radius_px 0: estimated).
// The radii shown are the middle 80 % of the rejected clusters'.
std::string likely_cause(const TrackingTally& t, const mrt_params& requested);

}  // namespace mrt::replay
