// mrt-publish's command line: the shared --publish* options and the pacing
// of a replayed recording (--pace, --start-at).
#pragma once

#include <string>
#include <vector>

#include "option_table.hpp"
#include "publish_options.hpp"

namespace mrt::publish {

struct MrtPublishOptions {
  PublishOptions publish;
  double pace_fps = 0;  // 0: each line as soon as it is read
  double start_at = 0;  // unix seconds of the first line's capture time; 0: now
};

// args excludes the program name. kError with `error`: one line naming the
// option, the value and what it expects.
tools::ParseOutcome parse_mrt_publish_options(const std::vector<std::string>& args, MrtPublishOptions& out,
                                              std::string& error);
std::string mrt_publish_help_text();

}  // namespace mrt::publish
