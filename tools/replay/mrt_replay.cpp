// mrt-replay: offline replay of recorded sessions through libmrt.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <opencv2/core/utils/logger.hpp>
#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "replay_options.hpp"
#include "replay_run.hpp"
#include "tool_exit.hpp"

int main(int argc, char** argv) {
  using namespace mrt::replay;
  const std::vector<std::string> args(argv + 1, argv + argc);
  ParseResult parsed = parse_replay_options(args);
  if (auto status = mrt::tools::exit_before_run(parsed.outcome, "mrt-replay", replay_help_text, parsed.error))
    return *status;
  // OpenCV's own warnings (video backends probing a file) would bury the
  // one error line this tool promises; its failures reach us as results.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET for FFmpeg's own log
  try {
    return run_replay(parsed.options, stderr);
  } catch (const std::exception& e) {
    // Out of memory or an OpenCV failure deep in a decoder: still one line.
    std::fprintf(stderr, "mrt-replay: error: %s\n", e.what());
    return 1;
  }
}
