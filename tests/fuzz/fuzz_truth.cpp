// libFuzzer target: the ground-truth JSON reader. A refusal is one line; what it accepts must
// survive a write and a re-read unchanged (format_truth is what write_truth
// puts on disk), so a parse that half-works is a finding too.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/truth_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mrt::tools::Truth t;
  std::string error;
  if (!mrt::tools::parse_truth(text, t, error)) {
    if (error.empty() || error.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const std::string once = mrt::tools::format_truth(t);
  mrt::tools::Truth again;
  if (!mrt::tools::parse_truth(once, again, error)) std::abort();
  if (mrt::tools::format_truth(again) != once) std::abort();
  return 0;
}
