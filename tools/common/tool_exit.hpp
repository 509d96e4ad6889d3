// What every tool does with its parse's outcome before it runs: --help and
// --version print on stdout and exit 0, a bad command line is one line on
// stderr naming the tool and exits 2. One place, so that the eight tools
// answer alike.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "parse_outcome.hpp"
#include "tool_version.hpp"

namespace mrt::tools {

// The exit status for an outcome that ends the tool before it runs, nothing
// for kRun. help_text is called only for --help (some tools build theirs from
// their option tables). The error line is "TOOL: error: WHY (see TOOL
// --help)": the parse's error names the option and what it expects.
template <class HelpText>
std::optional<int> exit_before_run(ParseOutcome outcome, const char *tool, HelpText &&help_text,
                                   const std::string &error) {
  switch (outcome) {
    case ParseOutcome::kHelp:
      std::fputs(std::string(help_text()).c_str(), stdout);
      return 0;
    case ParseOutcome::kVersion:
      std::fputs(version_line(tool).c_str(), stdout);
      return 0;
    case ParseOutcome::kError:
      std::fprintf(stderr, "%s: error: %s (see %s --help)\n", tool, error.c_str(), tool);
      return 2;
    case ParseOutcome::kRun:
      break;
  }
  return std::nullopt;
}

}  // namespace mrt::tools
