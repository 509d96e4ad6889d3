// The tracker options (mrt_params and the OpenCL device) that every tool
// which runs libmrt's tracker takes: one list, its checks and help lines,
// added to a tool's own OptionList through a member pointer.
#pragma once

#include <string>

#include "mrt/mrt.h"
#include "option_help.hpp"

namespace mrt::tools {

struct TrackerOptions {
  mrt_params params{};       // mrt_params_default(), then the options given
  std::string device;        // --device; "" = MRT_DEVICE or the library's choice
  bool bayer_given = false;  // --bayer was given (mrt-live: else its --pixel-format's)
};

// The library's defaults.
TrackerOptions default_tracker_options();

// --radius, --radius-min, --radius-max, --bayer, --colors, --detector,
// --votes, --no-downscale, --repeated-ids, --no-white-balance,
// --white-balance-grid, --sobel-threshold, --threads, --device: their
// checks and help lines (defaults read from mrt_params_default).
OptionList<TrackerOptions> tracker_option_list();

// The radius options together, as the library will check them when the
// tracker is made, named by their options so that the mistake is refused
// before any device is opened. "" when they fit.
std::string tracker_options_error(const TrackerOptions& tracker);

// Adds the tracker options to a tool's list; they write to `member`.
template <class Options>
void add_tracker_options(OptionList<Options>& list, TrackerOptions Options::*member) {
  list.add_nested(member, tracker_option_list());
}

}  // namespace mrt::tools
