// mrt-clc's command line, table-tested: good values reach ClcOptions, bad
// ones and wrong combinations give one line; no device is opened.
#include <catch2/catch.hpp>

#include "clc_options.hpp"

using mrt::tools::ParseOutcome;

namespace {
ParseOutcome parse(std::vector<std::string> args, mrt::clc::ClcOptions& o, std::string& error) {
  return mrt::clc::parse_clc_options(args, o, error);
}
}  // namespace

TEST_CASE("mrt-clc: good values reach the options", "[clc][options]") {
  mrt::clc::ClcOptions o;
  std::string error;
  REQUIRE(parse({"--stream", "--width", "1024", "--height=768", "--radius", "12.5", "--votes", "32", "--downscale",
                 "0", "--streams", "4", "--device", "pocl", "--define", "A=1", "--define", "B=2", "-o", "x.bin"},
                o, error) == ParseOutcome::kRun);
  CHECK(o.stream_build);
  CHECK(o.params.width == 1024);
  CHECK(o.params.height == 768);
  CHECK(o.params.radius_px == 12.5f);
  CHECK(o.params.votes == 32);
  CHECK(o.params.downscale == 0);
  CHECK(o.streams == 4);
  CHECK(o.device == "pocl");
  CHECK(o.out == "x.bin");
  CHECK(o.define_options() == "-DA=1 -DB=2");

  mrt::clc::ClcOptions d;
  REQUIRE(parse({"--list"}, d, error) == ParseOutcome::kRun);
  mrt_params defaults;
  mrt_params_default(&defaults);
  CHECK(d.list);
  CHECK(d.params.width == defaults.width);
  CHECK(d.params.votes == defaults.votes);
  CHECK(d.define_options().empty());
}

TEST_CASE("mrt-clc: bad values and combinations give one line", "[clc][options]") {
  struct Case {
    std::vector<std::string> args;
    const char* error;
  };
  const std::vector<Case> cases = {
      {{"--width", "1", "--list"}, "--width '1': expects a width in px in 2..65534"},
      {{"--height", "65535", "--list"}, "--height '65535': expects a height in px in 2..65534"},
      {{"--radius", "1.5", "--list"}, "--radius '1.5': expects a radius in px in 2..200"},
      {{"--votes", "20", "--list"}, "--votes '20': expects '16' or '32'"},
      {{"--downscale", "2", "--list"}, "--downscale '2': expects '0' or '1'"},
      {{"--streams", "3", "--stream-defines"}, "--streams '3': expects '1', '2' or '4'"},
      {{"--define", "", "--list"}, "--define '': expects NAME=VALUE"},
      {{"-o", "x.bin", "--list"}, "give exactly one of -o, --record, --stream-defines, --list"},
      {{}, "give exactly one of"},
      {{"--stream", "--width", "64", "--height", "64", "--list"}, "--stream goes with -o FILE"},
      {{"--bogus"}, "unknown option '--bogus'"},
      {{"stray", "--list"}, "unknown argument 'stray'"},
      {{"-o"}, "-o needs a value"},
  };
  for (const Case& c : cases) {
    mrt::clc::ClcOptions o;
    std::string error;
    CHECK(parse(c.args, o, error) == ParseOutcome::kError);
    INFO(error);
    CHECK(error.find(c.error) != std::string::npos);
    CHECK(error.find('\n') == std::string::npos);
  }
}

TEST_CASE("mrt-clc: --help and --version, and the ranges in the help", "[clc][options]") {
  mrt::clc::ClcOptions o;
  std::string error;
  CHECK(parse({"-h"}, o, error) == ParseOutcome::kHelp);
  CHECK(parse({"--list", "--help"}, o, error) == ParseOutcome::kHelp);
  CHECK(parse({"--version"}, o, error) == ParseOutcome::kVersion);
  const std::string h = mrt::clc::clc_help_text();
  for (const char* line : {"--width W", "2..65534", "2..200", "16|32", "1|2|4", "-h, --help", "--version"})
    CHECK_THAT(h, Catch::Contains(line));
}
