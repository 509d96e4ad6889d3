#include "bench_options.hpp"

#include "option_help.hpp"
#include "strict_number.hpp"


namespace mrt::bench {
using mrt::tools::parse_int;

std::string SetSpec::name() const {
  return std::to_string(size) + "x" + std::to_string(robots) + (two_colors ? "b" : "");
}

std::vector<SetSpec> default_sets() {
  return {{2048, 4, false},  {2048, 16, false}, {2048, 64, false}, {2048, 128, false},
          {2048, 256, false}, {1024, 64, false}, {4096, 64, false}};
}

std::vector<SetSpec> quick_sets() { return {{1024, 16, false}, {2048, 64, false}}; }

bool parse_set(const std::string& text, SetSpec& out, std::string& error) {
  std::string t = text;
  SetSpec s;
  if (!t.empty() && (t.back() == 'b' || t.back() == 'B')) {
    s.two_colors = true;
    t.pop_back();
  }
  const size_t x = t.find_first_of("xX");
  long size = 0, robots = 0;
  if (x == std::string::npos || !parse_int(t.substr(0, x), kSetSizeMin, kSetSizeMax, size) ||
      !parse_int(t.substr(x + 1), 1, kSetRobotsMax, robots)) {
    error = "set '" + text + "' is not SIZExROBOTS[b] (e.g. 2048x64, 2048x256b; size " +
            tools::range_text(kSetSizeMin, kSetSizeMax) + ", " + tools::range_text(1, kSetRobotsMax) + " robots)";
    return false;
  }
  if (size % 4 != 0) {
    // The tracker needs even sizes and the 2x downscale an even half.
    error = "set '" + text + "': size must be a multiple of 4";
    return false;
  }
  s.size = static_cast<int>(size);
  s.robots = static_cast<int>(robots);
  out = s;
  return true;
}

namespace {

// What the parse fills: the options, and which of them the user gave (--quick
// changes only the defaults).
struct BenchCommandLine {
  BenchOptions options;
  bool reps_given = false, warmup_given = false, frames_given = false;
};

using Row = tools::OptionRow<BenchCommandLine>;

template <class T>
tools::RangedOptionSpec<BenchCommandLine> count(T BenchOptions::*field, long long lo, long long hi,
                                                const char* what) {
  return tools::part_option(&BenchCommandLine::options, tools::integer_option(field, lo, hi, what));
}

tools::OptionSpec<BenchCommandLine> switch_off(bool BenchOptions::*field) {
  return {false, [field](const std::string&, BenchCommandLine& c) -> std::string {
            c.options.*field = false;
            return "";
          }};
}

std::string set_list(const std::vector<SetSpec>& sets) {
  std::string text;
  for (const SetSpec& s : sets) text += (text.empty() ? "" : ",") + s.name();
  return text;
}

std::vector<Row> option_rows() {
  using C = BenchCommandLine;
  tools::OptionSpec<C> device = {true, [](const std::string& v, C& c) -> std::string {
                                   if (v.empty()) return "expects a device spec";
                                   c.options.device = v;
                                   return "";
                                 }};
  tools::OptionSpec<C> sets = {true, [](const std::string& v, C& c) -> std::string {
                                 return tools::list_option<BenchOptions, SetSpec>(
                                            &BenchOptions::sets,
                                            [](const std::string& part, SetSpec& s) {
                                              std::string err;
                                              return parse_set(part, s, err) ? std::string() : err;
                                            },
                                            "a list such as 2048x64,4096x64")
                                     .handle(v, c.options);
                               }};
  tools::OptionSpec<C> json = {true, [](const std::string& v, C& c) -> std::string {
                                 if (v.empty()) return "expects a file name or '-' for stdout";
                                 c.options.json = v;
                                 return "";
                               }};
  return {
      tools::help_paragraph<C>("Options:\n"),
      tools::option_row<C>({"--device"}, "SPEC",
                           "OpenCL device for mrt (see mrt_context_create: cpu, gpu, pocl, N:M, a name "
                           "substring, or a program binary named by a path with a '/' or binary:FILE); "
                           "default MRT_DEVICE or the library's choice",
                           device),
      tools::option_row<C>({"--sets"}, "LIST",
                           "comma-separated SIZExROBOTS[b] sets, b = half the rings blue (two colours), "
                           "size " + tools::range_text(kSetSizeMin, kSetSizeMax) + " (a multiple of 4), " +
                               tools::range_text(1, kSetRobotsMax) + " robots; default " + set_list(default_sets()) +
                               " (beyond 64 robots of a colour ids repeat)",
                           sets),
      tools::option_row<C>({"--reps"}, "N",
                           "timed frames per measurement, {range} (default 10; warm-up frames are not counted)",
                           tools::noting_given(&C::reps_given, count(&BenchOptions::reps, 1, 100000, "a count"))),
      tools::option_row<C>({"--warmup"}, "N", "untimed frames per tracker first, {range} (default 2)",
                           tools::noting_given(&C::warmup_given, count(&BenchOptions::warmup, 0, 1000, "a count"))),
      tools::option_row<C>({"--frames"}, "N", "distinct rendered frames per set and thread, {range} (default 4)",
                           tools::noting_given(&C::frames_given, count(&BenchOptions::frames, 1, 64, "a count"))),
      tools::option_row<C>({"--inflight"}, "K",
                           "throughput with 1..K trackers on one context, each in its own thread with its "
                           "own frames, K in {range} (default 2)",
                           count(&BenchOptions::inflight, 1, 64, "a count")),
      tools::option_row<C>({"--seed"}, "N", "scene seed, {range} (default 1)",
                           count(&BenchOptions::seed, 0, 1LL << 40, "a number")),
      tools::option_row<C>({"--no-opencv"}, "", "skip the OpenCV CPU baseline", switch_off(&BenchOptions::opencv)),
      tools::option_row<C>({"--no-white-balance"}, "", "mrt without its automatic white balance",
                           switch_off(&BenchOptions::white_balance)),
      tools::option_row<C>({"--calibrated"}, "",
                           "also each set's frames through a calibrated rig, side by side with the "
                           "uncalibrated frame: a 2 x 2 grid of ideal pinhole cameras, one per quadrant, "
                           "through mrt_track_cameras (field mapping and overlap fusion)",
                           tools::OptionSpec<C>{false, [](const std::string&, C& c) -> std::string {
                                                  c.options.calibrated = true;
                                                  return "";
                                                }}),
      tools::option_row<C>({"--paced"}, "MS",
                           "also each set's latency one frame at a time with MS ({range}) of idle before "
                           "each frame, as frames at a camera's rate come: the cores left to sleep in the "
                           "pause, and kept awake by idle-priority spinning threads (mrt-live --keep-awake), "
                           "in alternating blocks",
                           count(&BenchOptions::paced_ms, 1, 1000, "milliseconds")),
      tools::option_row<C>({"--quick"}, "",
                           "CI smoke run: sets " + set_list(quick_sets()) + ", 3 reps, 1 warm-up, 2 frames (explicit "
                           "options still win)",
                           tools::OptionSpec<C>{false, [](const std::string&, C& c) -> std::string {
                                                  c.options.quick = true;
                                                  return "";
                                                }}),
      tools::option_row<C>({"--json"}, "FILE",
                           "also write the results as one JSON object; '-' writes it to stdout and moves "
                           "the table to stderr",
                           json),
  };
}

}  // namespace

ParseResult parse_bench_options(const std::vector<std::string>& args) {
  ParseResult r;
  BenchCommandLine c;
  std::vector<std::string> inputs;
  r.outcome = tools::parse_with_table(args, tools::table_of(option_rows()), c, inputs, r.error);
  if (r.outcome != ParseOutcome::kRun) return r;
  if (!inputs.empty()) {
    r.outcome = ParseOutcome::kError;
    r.error = "unexpected argument '" + inputs.front() + "' (mrt-bench takes options only)";
    return r;
  }
  BenchOptions& o = c.options;
  if (o.quick) {
    if (!c.reps_given) o.reps = 3;
    if (!c.warmup_given) o.warmup = 1;
    if (!c.frames_given) o.frames = 2;
  }
  if (o.sets.empty()) o.sets = o.quick ? quick_sets() : default_sets();
  r.options = o;
  r.outcome = ParseOutcome::kRun;
  return r;
}

std::string bench_help_text() {
  return "Usage: mrt-bench [OPTIONS]\n"
         "\n"
         "Renders synthetic arena frames (tools/render), tracks them with mrt and, in\n"
         "the same run, with the same pipeline built from OpenCV on the CPU, and reports\n"
         "per-stage times, latency, throughput, accuracy and mrt's speed-up.\n"
         "\n" +
         tools::help_with_version_of(option_rows()) +
         "\n"
         "Exit status: 0 on success, 1 when a run failed, 2 on bad options.\n";
}

}  // namespace mrt::bench
