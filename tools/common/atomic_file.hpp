// Writes a file so that it is either complete or absent: into a temporary
// name first, renamed over the target only once every byte is written. A
// crash or a full disk never leaves a partial file that looks complete.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace mrt::tools {

// `fill` writes the content; false from it (or a stream error) aborts.
bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&)>& fill,
                           std::string& error);

}  // namespace mrt::tools
