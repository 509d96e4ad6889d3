// mrt-fuse's command line.
#pragma once

#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "option_table.hpp"
#include "ssl_publisher.hpp"
#include "world_frame.hpp"

namespace mrt::fuse {

struct FuseOptions {
  publish::PublishTarget listen;  // SSL-Vision's detection group, 224.5.23.2:10006
  std::string interface_addr;     // "" = any
  publish::PublishTarget tracked{"224.5.23.2", publish::kTrackedPort};
  bool publish_tracked = true;
  bool json = false;  // tracks as JSON lines on stdout
  double match_tolerance_ms = 0;  // 0: half the measured frame period
  int cameras = 0;                // 0: the cameras heard in the last second
  MergeConfig merge;
  double duration_s = 0;   // 0: until SIGINT / SIGTERM
  double idle_exit_s = 0;  // > 0: stop after this long without a packet (replays, tests)
  mrt_filter_params filter{};
};

tools::ParseOutcome parse_fuse_options(const std::vector<std::string>& args, FuseOptions& out, std::string& error);
std::string fuse_help_text();

}  // namespace mrt::fuse
