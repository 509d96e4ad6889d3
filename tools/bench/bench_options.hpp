// Command line of mrt-bench: which frame sets, how many repetitions, where
// the JSON goes.
#pragma once

#include <string>
#include <vector>

#include "parse_outcome.hpp"

namespace mrt::bench {

// One frame set: `robots` markers on a size x size arena frame. Beyond 64
// robots of one colour the renderer repeats ids, which the tracker handles
// (robots are told apart by position); `two_colors` makes half the rings blue.
struct SetSpec {
  int size = 2048;
  int robots = 64;
  bool two_colors = false;
  std::string name() const;  // "2048x64", "2048x128b"
};

struct BenchOptions {
  std::string device;        // "" = MRT_DEVICE or the library's choice
  int reps = 10;             // timed frames per measurement, warm-up excluded
  int warmup = 2;            // untimed frames per tracker before timing
  int frames = 4;            // distinct rendered frames per set and thread
  int inflight = 2;          // throughput measured for K = 1 .. inflight trackers
  std::vector<SetSpec> sets;
  bool opencv = true;
  bool white_balance = true;  // mrt_params.white_balance
  bool quick = false;
  bool calibrated = false;   // also time each set through a 2 x 2 calibrated rig (bench_rig.hpp)
  int paced_ms = 0;          // > 0: also each set's latency with this idle pause before each frame
  std::string json;          // "" = none, "-" = stdout
  unsigned long long seed = 1;
};

using ParseOutcome = tools::ParseOutcome;

struct ParseResult {
  ParseOutcome outcome = ParseOutcome::kError;
  BenchOptions options;
  std::string error;  // one line, set when outcome == kError
};

// The sets the issue asks for, in report order.
std::vector<SetSpec> default_sets();
// The smaller list --quick uses when --sets is not given.
std::vector<SetSpec> quick_sets();

// A set's bounds, for parse_set and --help alike.
constexpr long kSetSizeMin = 64, kSetSizeMax = 16384, kSetRobotsMax = 4096;

// "SIZExROBOTS[b]" (b: two ring colours), e.g. "2048x64" or "2048x256b".
bool parse_set(const std::string& text, SetSpec& out, std::string& error);

// args excludes the program name. Accepts "--opt VALUE" and "--opt=VALUE"
// (tools::parse_with_table); --sets replaces the default sets.
ParseResult parse_bench_options(const std::vector<std::string>& args);

std::string bench_help_text();

}  // namespace mrt::bench
