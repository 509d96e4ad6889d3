#include "bench_options.hpp"

#include "strict_number.hpp"

#include <cerrno>
#include <cstdlib>
#include <sstream>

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
  if (x == std::string::npos || !parse_int(t.substr(0, x), 64, 16384, size) ||
      !parse_int(t.substr(x + 1), 1, 4096, robots)) {
    error = "set '" + text + "' is not SIZExROBOTS[b] (e.g. 2048x64, 2048x256b; size 64..16384, 1..4096 robots)";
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

ParseResult parse_bench_options(const std::vector<std::string>& args) {
  ParseResult r;
  BenchOptions& o = r.options;
  bool reps_given = false, sets_given = false, frames_given = false, warmup_given = false;
  auto fail = [&](const std::string& msg) {
    r.outcome = ParseOutcome::kError;
    r.error = msg;
    return r;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    std::string opt = args[i], value;
    bool has_value = false;
    const size_t eq = opt.find('=');
    if (opt.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = opt.substr(eq + 1);
      opt = opt.substr(0, eq);
      has_value = true;
    }
    auto need_value = [&](std::string& v) {
      if (has_value) {
        v = value;
        return true;
      }
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      return true;
    };
    auto no_value = [&]() { return !has_value; };
    long n = 0;
    std::string v;
    if (opt == "--help" || opt == "-h") {
      r.outcome = ParseOutcome::kHelp;
      return r;
    } else if (opt == "--device") {
      if (!need_value(v)) return fail("--device expects a device spec");
      o.device = v;
    } else if (opt == "--reps") {
      if (!need_value(v) || !parse_int(v, 1, 100000, n)) return fail("--reps expects a count (1..100000)");
      o.reps = static_cast<int>(n);
      reps_given = true;
    } else if (opt == "--warmup") {
      if (!need_value(v) || !parse_int(v, 0, 1000, n)) return fail("--warmup expects a count (0..1000)");
      o.warmup = static_cast<int>(n);
      warmup_given = true;
    } else if (opt == "--frames") {
      if (!need_value(v) || !parse_int(v, 1, 64, n)) return fail("--frames expects a count (1..64)");
      o.frames = static_cast<int>(n);
      frames_given = true;
    } else if (opt == "--inflight") {
      if (!need_value(v) || !parse_int(v, 1, 64, n)) return fail("--inflight expects a count (1..64)");
      o.inflight = static_cast<int>(n);
    } else if (opt == "--seed") {
      if (!need_value(v) || !parse_int(v, 0, 1L << 40, n)) return fail("--seed expects a number");
      o.seed = static_cast<unsigned long long>(n);
    } else if (opt == "--sets") {
      if (!need_value(v) || v.empty()) return fail("--sets expects a list such as 2048x64,4096x64");
      o.sets.clear();
      std::stringstream in(v);
      std::string part;
      while (std::getline(in, part, ',')) {
        SetSpec s;
        std::string err;
        if (!parse_set(part, s, err)) return fail("--sets: " + err);
        o.sets.push_back(s);
      }
      if (o.sets.empty()) return fail("--sets expects at least one set");
      sets_given = true;
    } else if (opt == "--json") {
      if (!need_value(v) || v.empty()) return fail("--json expects a file name or '-' for stdout");
      o.json = v;
    } else if (opt == "--no-opencv") {
      if (!no_value()) return fail("--no-opencv takes no value");
      o.opencv = false;
    } else if (opt == "--no-white-balance") {
      if (!no_value()) return fail("--no-white-balance takes no value");
      o.white_balance = false;
    } else if (opt == "--calibrated") {
      if (!no_value()) return fail("--calibrated takes no value");
      o.calibrated = true;
    } else if (opt == "--quick") {
      if (!no_value()) return fail("--quick takes no value");
      o.quick = true;
    } else {
      return fail("unknown option '" + args[i] + "' (see --help)");
    }
  }
  if (o.quick) {
    if (!reps_given) o.reps = 3;
    if (!warmup_given) o.warmup = 1;
    if (!frames_given) o.frames = 2;
  }
  if (!sets_given) o.sets = o.quick ? quick_sets() : default_sets();
  r.outcome = ParseOutcome::kRun;
  return r;
}

std::string bench_help_text() {
  return R"(Usage: mrt-bench [OPTIONS]

Renders synthetic arena frames (tools/render), tracks them with mrt and, in
the same run, with the same pipeline built from OpenCV on the CPU, and reports
per-stage times, latency, throughput, accuracy and mrt's speed-up.

Options:
  --device SPEC     OpenCL device for mrt (see mrt_context_create: cpu, gpu,
                    pocl, N:M, a name substring, or a program binary named
                    by a path with a '/' or binary:FILE); default MRT_DEVICE
                    or the library's choice
  --sets LIST       comma-separated SIZExROBOTS[b] sets, b = half the rings
                    blue (two colours); default
                    2048x4,2048x16,2048x64,2048x128,2048x256,1024x64,4096x64
                    (beyond 64 robots of a colour ids repeat)
  --reps N          timed frames per measurement (default 10; warm-up
                    frames are not counted)
  --warmup N        untimed frames per tracker first (default 2)
  --frames N        distinct rendered frames per set and thread (default 4)
  --inflight K      throughput with 1..K trackers on one context, each in
                    its own thread with its own frames (default 2)
  --seed N          scene seed (default 1)
  --no-opencv       skip the OpenCV CPU baseline
  --no-white-balance  mrt without its automatic white balance
  --calibrated      also each set's frames through a calibrated rig, side by
                    side with the uncalibrated frame: its 2 x 2 grid of
                    ideal pinhole cameras, one per quadrant, through
                    mrt_track_cameras (field mapping and overlap fusion)
  --quick           CI smoke run: sets 1024x16,2048x64, 3 reps, 1 warm-up,
                    2 frames (explicit options still win)
  --json FILE       also write the results as one JSON object; '-' writes it
                    to stdout and moves the table to stderr
  -h, --help        this text

Exit status: 0 on success, 1 when a run failed, 2 on bad options.
)";
}

}  // namespace mrt::bench
