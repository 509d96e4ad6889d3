// Command-line numbers, whole string only: "16x" or "" must not silently
// become 16 or 0, and out-of-range values are refused, not clamped.
#pragma once

#include <string>

namespace mrt::tools {

bool parse_int(const std::string& text, long lo, long hi, long& out);
bool parse_float(const std::string& text, double lo, double hi, double& out);

}  // namespace mrt::tools
