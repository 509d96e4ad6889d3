// libFuzzer target: mrt-replay's command-line parser. The input is split at
// NUL bytes into arguments. A run outcome must carry parameters the library
// accepts (the frame size comes from the first frame, later), an
// error outcome a message (it may quote the user's own argument, newlines and
// all).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "api/params.hpp"
#include "replay_options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args(1);
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0)
      args.emplace_back();
    else
      args.back() += static_cast<char>(data[i]);
  }
  const mrt::replay::ParseResult r = mrt::replay::parse_replay_options(args);
  switch (r.outcome) {
    case mrt::replay::ParseOutcome::kError:
      if (r.error.empty()) std::abort();
      break;
    case mrt::replay::ParseOutcome::kRun: {
      if (r.options.inputs.empty()) std::abort();
      mrt_params p = r.options.tracker.params;
      p.width = 1024;
      p.height = 1024;
      std::string why;
      // --radius takes 1..1000 and leaves the finer limits (4..200, 8 with
      // the downscale) to the library, which names them when the tracker is
      // made; every other option must only let valid values through.
      const mrt_status s = mrt::validate_params(p, why);
      if (s != MRT_SUCCESS && why.find("radius_px") == std::string::npos) std::abort();
      break;
    }
    default:
      break;
  }
  return 0;
}
