// mrt-live: GigE Vision cameras -> libmrt -> poses, live.
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "live_options.hpp"
#include "live_run.hpp"
#include "tool_exit.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  using namespace mrt::live;
  const std::vector<std::string> args(argv + 1, argv + argc);
  ParseResult parsed = parse_live_options(args);
  if (auto status = mrt::tools::exit_before_run(parsed.outcome, "mrt-live", live_help_text, parsed.error))
    return *status;
  // Ctrl-C ends the session cleanly (cameras stopped, summary printed); a
  // second one still does, as the loop checks the flag at least every 20 ms.
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a closed pose pipe is a write error, not a kill
  try {
    return run_live(parsed.options, g_stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrt-live: error: %s\n", e.what());
    return 1;
  }
}
