// What a command line asks of a tool: run, print its help or its version,
// or refuse (the parse's error says why). Every tool's parser returns one
// (option_table.hpp); tool_exit.hpp says what each tool then does.
#pragma once

namespace mrt::tools {

enum class ParseOutcome { kRun, kHelp, kVersion, kError };

}  // namespace mrt::tools
