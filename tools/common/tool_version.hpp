// The --version line every tool prints: its own version (the headers it was
// built with) and the library's it runs with, as mrt-replay and mrt-live do.
#pragma once

#include <string>

#include "mrt/mrt.h"

namespace mrt::tools {

inline std::string version_line(const char *tool) {
  return std::string(tool) + " " + MRT_VERSION_STRING + " (libmrt " + mrt_version_string() + ")\n";
}

}  // namespace mrt::tools
