// The --publish* options, shared by mrt-live and mrt-publish so that both
// spell and check them the same way.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ssl_publisher.hpp"

namespace mrt::publish {

struct PublishOptions {
  std::optional<PublishTarget> target;  // set by --publish
  std::optional<PublishTarget> tracked_target;  // set by --publish-tracked (TrackerWrapperPacket)
  FieldMapping mapping;
  bool origin_given = false;  // else the tool puts field (0, 0) at the arena centre
  unsigned camera_id = 0;
};

// true if `name` is one of the --publish* options (all take a value).
bool is_publish_option(const std::string& name);
// "" when the value is fine, else why not.
std::string apply_publish_option(const std::string& name, const std::string& value,
                                 PublishOptions& out);

// Help lines for the options, indented like the tools' other options.
std::string publish_help_text();

// Every --publish* name that is_publish_option takes, for a tool's option table.
const std::vector<std::string>& publish_option_names();

}  // namespace mrt::publish
