// mrt-bench's command line, table-tested: good values reach BenchOptions,
// bad ones give one line naming the option, the value and what it expects.
#include <catch2/catch.hpp>

#include "bench_options.hpp"

using namespace mrt::bench;

namespace {
ParseResult parse(std::vector<std::string> args) { return parse_bench_options(args); }
}  // namespace

TEST_CASE("mrt-bench: good values reach the options", "[bench][options]") {
  const ParseResult r = parse({"--device", "pocl", "--reps", "7", "--warmup=0", "--frames", "3", "--inflight", "4",
                               "--seed", "1099511627776", "--sets", "1024x16,2048x256b", "--no-opencv",
                               "--no-white-balance", "--paced", "33", "--json", "-"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.paced_ms == 33);
  CHECK(r.options.device == "pocl");
  CHECK(r.options.reps == 7);
  CHECK(r.options.warmup == 0);
  CHECK(r.options.frames == 3);
  CHECK(r.options.inflight == 4);
  CHECK(r.options.seed == (1ULL << 40));
  REQUIRE(r.options.sets.size() == 2);
  CHECK(r.options.sets[0].name() == "1024x16");
  CHECK(r.options.sets[1].name() == "2048x256b");
  CHECK_FALSE(r.options.opencv);
  CHECK_FALSE(r.options.white_balance);
  CHECK(r.options.json == "-");
}

TEST_CASE("mrt-bench: --quick changes the defaults, not what was given", "[bench][options]") {
  const ParseResult plain = parse({});
  REQUIRE(plain.outcome == ParseOutcome::kRun);
  CHECK(plain.options.reps == 10);
  CHECK(plain.options.sets.size() == default_sets().size());
  const ParseResult quick = parse({"--quick"});
  REQUIRE(quick.outcome == ParseOutcome::kRun);
  CHECK(quick.options.reps == 3);
  CHECK(quick.options.warmup == 1);
  CHECK(quick.options.frames == 2);
  CHECK(quick.options.sets.size() == quick_sets().size());
  const ParseResult mixed = parse({"--reps", "2", "--quick", "--sets", "1024x16"});
  REQUIRE(mixed.outcome == ParseOutcome::kRun);
  CHECK(mixed.options.reps == 2);
  CHECK(mixed.options.warmup == 1);
  REQUIRE(mixed.options.sets.size() == 1);
  CHECK(mixed.options.sets[0].name() == "1024x16");
}

TEST_CASE("mrt-bench: bad values name the option, the value and what it expects", "[bench][options]") {
  struct Case {
    std::vector<std::string> args;
    const char* error;
  };
  const std::vector<Case> cases = {
      {{"--reps", "0"}, "--reps '0': expects a count in 1..100000"},
      {{"--reps", "2.5"}, "--reps '2.5': expects a count in 1..100000"},
      {{"--warmup", "1001"}, "--warmup '1001': expects a count in 0..1000"},
      {{"--paced", "0"}, "--paced '0': expects milliseconds in 1..1000"},
      {{"--frames", "65"}, "--frames '65': expects a count in 1..64"},
      {{"--inflight", "x"}, "--inflight 'x': expects a count in 1..64"},
      {{"--seed", "-1"}, "--seed '-1': expects a number in 0..1099511627776"},
      {{"--sets", "2048y64"}, "--sets '2048y64': set '2048y64' is not SIZExROBOTS[b]"},
      {{"--sets", "1026x4"}, "size must be a multiple of 4"},
      {{"--sets", ""}, "--sets '': expects a list such as 2048x64,4096x64"},
      {{"--json", ""}, "--json '': expects a file name or '-' for stdout"},
      {{"--device", ""}, "--device '': expects a device spec"},
      {{"--reps"}, "--reps needs a value"},
      {{"--quick=1"}, "--quick takes no value"},
      {{"--frobnicate"}, "unknown option '--frobnicate'"},
      {{"extra"}, "unexpected argument 'extra'"},
  };
  for (const Case& c : cases) {
    const ParseResult r = parse(c.args);
    INFO(c.args.front() << " -> " << r.error);
    CHECK(r.outcome == ParseOutcome::kError);
    CHECK(r.error.find(c.error) != std::string::npos);
    CHECK(r.error.find('\n') == std::string::npos);
  }
}

TEST_CASE("mrt-bench: --help and --version, and the ranges in the help", "[bench][options]") {
  CHECK(parse({"--reps", "3", "-h"}).outcome == ParseOutcome::kHelp);
  CHECK(parse({"--help"}).outcome == ParseOutcome::kHelp);
  CHECK(parse({"--version"}).outcome == ParseOutcome::kVersion);
  const std::string h = bench_help_text();
  for (const char* line : {"--reps N", "1..100000", "--warmup N", "0..1000", "0..1099511627776", "64..16384",
                           "1..4096 robots", "-h, --help", "--version"})
    CHECK_THAT(h, Catch::Contains(line));
}
