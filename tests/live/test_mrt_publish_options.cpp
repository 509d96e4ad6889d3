// mrt-publish's command line, table-tested: the shared --publish* options,
// --pace (also arv-camera-test's --frequency) and --start-at; no socket.
#include <catch2/catch.hpp>

#include "mrt_publish_options.hpp"

using mrt::tools::ParseOutcome;

namespace {
ParseOutcome parse(std::vector<std::string> args, mrt::publish::MrtPublishOptions& o, std::string& error) {
  return mrt::publish::parse_mrt_publish_options(args, o, error);
}
}  // namespace

TEST_CASE("mrt-publish: good values reach the options", "[publish][options]") {
  mrt::publish::MrtPublishOptions o;
  std::string error;
  REQUIRE(parse({"--publish", "127.0.0.1:9000", "--publish-scale", "2.5", "--publish-origin", "10,20",
                 "--publish-camera-id=3", "--pace", "30", "--start-at", "1700000000.5"},
                o, error) == ParseOutcome::kRun);
  REQUIRE(o.publish.target.has_value());
  CHECK(o.publish.target->port == 9000);
  CHECK(o.publish.mapping.mm_per_px == 2.5);
  CHECK(o.publish.origin_given);
  CHECK(o.publish.camera_id == 3u);
  CHECK(o.pace_fps == 30);
  CHECK(o.start_at == 1700000000.5);

  mrt::publish::MrtPublishOptions f;
  REQUIRE(parse({"--frequency", "15"}, f, error) == ParseOutcome::kRun);
  CHECK(f.pace_fps == 15);
  CHECK_FALSE(f.publish.target.has_value());
}

TEST_CASE("mrt-publish: bad values name the option, the value and what it expects", "[publish][options]") {
  struct Case {
    std::vector<std::string> args;
    const char* error;
  };
  const std::vector<Case> cases = {
      {{"--pace", "0"}, "--pace '0': expects frames per second in 0.01..10000"},
      {{"--frequency", "x"}, "--frequency 'x': expects frames per second in 0.01..10000"},
      {{"--pace", "5", "--start-at", "0"}, "--start-at '0': expects a unix time in seconds"},
      {{"--start-at", "1700000000"}, "--start-at needs --pace"},
      {{"--publish-scale", "0"}, "--publish-scale '0': expects millimetres per pixel"},
      {{"--publish-camera-id", "1000001"}, "--publish-camera-id '1000001': expects a number in 0..1000000"},
      {{"--publish-origin", "1"}, "--publish-origin '1'"},
      {{"--publish"}, "--publish needs a value"},
      {{"--nope"}, "unknown option '--nope'"},
      // Taken and ignored before: mrt-publish sends detections only.
      {{"--publish-tracked", "127.0.0.1:10010"}, "--publish-tracked '127.0.0.1:10010': not in mrt-publish"},
      {{"poses.jsonl"}, "unexpected argument 'poses.jsonl'"},
  };
  for (const Case& c : cases) {
    mrt::publish::MrtPublishOptions o;
    std::string error;
    CHECK(parse(c.args, o, error) == ParseOutcome::kError);
    INFO(error);
    CHECK(error.find(c.error) != std::string::npos);
    CHECK(error.find('\n') == std::string::npos);
  }
}

TEST_CASE("mrt-publish: --help and --version, and the ranges in the help", "[publish][options]") {
  mrt::publish::MrtPublishOptions o;
  std::string error;
  CHECK(parse({"-h"}, o, error) == ParseOutcome::kHelp);
  CHECK(parse({"--version"}, o, error) == ParseOutcome::kVersion);
  const std::string h = mrt::publish::mrt_publish_help_text();
  for (const char* line : {"--pace, --frequency FPS", "0.01..10000", "1e-06..1000000", "0..1000000",
                           "-h, --help", "--version"})
    CHECK_THAT(h, Catch::Contains(line));
  CHECK_THAT(h, !Catch::Contains("--publish-tracked"));  // refused, so not offered
  // The shared lines mrt-replay and mrt-live print come from the same rows.
  CHECK_THAT(mrt::publish::publish_help_text(), Catch::Contains("--publish-camera-id N") &&
                                                    Catch::Contains("0..1000000"));
}
