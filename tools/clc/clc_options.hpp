// mrt-clc's command line: what to build or record, for which device, and the
// streaming form's sizes.
#pragma once

#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "option_table.hpp"

namespace mrt::clc {

struct ClcOptions {
  std::string device;                // "" = the library's choice
  std::string out;                   // -o: the program binary to write
  std::string record;                // --record: the binary to write the record of
  std::vector<std::string> defines;  // --define NAME=VALUE, in order
  bool list = false;                 // --list
  bool stream_defines = false;       // --stream-defines
  bool stream_build = false;         // --stream
  mrt_params params{};               // the streaming form's sizes; mrt_params_default's elsewhere
  int streams = 1;
  // "-DA=1 -DB=2": the --define values as build options.
  std::string define_options() const;
};

// args excludes the program name. kRun only with exactly one of -o,
// --record, --stream-defines, --list, and --stream with -o or --record;
// kError with one line in `error`.
tools::ParseOutcome parse_clc_options(const std::vector<std::string>& args, ClcOptions& out, std::string& error);
std::string clc_help_text();

}  // namespace mrt::clc
