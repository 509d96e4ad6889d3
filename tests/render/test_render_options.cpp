// mrt-render's command line, table-tested: values reach RenderOptions, bad
// ones give one line naming the option, the value and what it expects, and
// the options that do not go together are refused before anything renders.
#include <catch2/catch.hpp>

#include "render_options.hpp"

using mrt::render::RenderOptions;
using mrt::tools::ParseOutcome;

namespace {
struct Parsed {
  ParseOutcome outcome;
  RenderOptions options;
  std::string error;
};
Parsed parse(std::vector<std::string> args) {
  Parsed p;
  p.outcome = mrt::render::parse_render_options(args, p.options, p.error);
  return p;
}
}  // namespace

TEST_CASE("mrt-render: single-frame and optics values reach the options", "[render][options]") {
  const Parsed p = parse({"--out", "/tmp/o", "--frames", "3", "--width", "512", "--height=256", "--robots", "9",
                          "--radius", "11.5", "--bayer", "RGGB", "--blue-fraction", "0.5", "--touching", "0",
                          "--no-seams", "--distractors", "4", "--light", "0.2", "--gain", "1,1.5,2,0.5", "--seed",
                          "18446744073709551615", "--optics", "harsh", "--exposure", "0.5..1.5",
                          "--radius-scale", "1,1.1,0.9,1", "--distortion", "0.02", "--noise", "4",
                          "--white-balance-gains", "1,1,1,2,1,1,1,1,3,1,1,1"});
  INFO(p.error);
  REQUIRE(p.outcome == ParseOutcome::kRun);
  const RenderOptions& o = p.options;
  CHECK(o.out_dir == "/tmp/o");
  CHECK(o.frames == 3);
  CHECK(o.layout.width == 512);
  CHECK(o.layout.height == 256);
  CHECK(o.size_asked);
  CHECK(o.layout.robots == 9);
  CHECK(o.layout.radius_px == 11.5);
  CHECK(o.bayer == MRT_BAYER_RGGB);
  CHECK(o.layout.blue_fraction == 0.5);
  CHECK(o.layout.touching_fraction == 0);
  CHECK_FALSE(o.layout.across_seams);
  CHECK(o.layout.distractors == 4);
  CHECK(o.distractors_asked);
  CHECK(o.imaging.light_gradient == 0.2);
  CHECK(o.imaging.camera_gain[1] == 1.5);
  CHECK(o.seed == 18446744073709551615ULL);
  CHECK(o.optics.exposure.lo[0] == 0.5);
  CHECK(o.optics.exposure.hi[3] == 1.5);
  CHECK(o.optics.radius_scale.lo[1] == 1.1);
  CHECK(o.optics.distortion.lo[2] == 0.02);  // after --optics harsh: later options win
  CHECK(o.optics.noise_sigma == 4);
  CHECK(o.optics.white_balance[0].lo[1] == 2);  // R of camera TR
  CHECK(o.optics.white_balance[2].lo[2] == 3);  // B of camera BL
  CHECK_FALSE(o.rig_mode());
}

TEST_CASE("mrt-render: sequence and rig values reach the options", "[render][options]") {
  const Parsed s = parse({"--sequence", "--out", "d", "--frequency", "60", "--max-speed", "200", "--max-turn", "1",
                          "--max-accel", "300", "--exposure-ms", "2", "--misprint-fraction", "0.01",
                          "--hide-fraction", "0.02", "--hide-robot", "2:10:18", "--hide-robot", "3:0:1"});
  INFO(s.error);
  REQUIRE(s.outcome == ParseOutcome::kRun);
  CHECK(s.options.sequence);
  CHECK(s.options.seq_spec.fps == 60);
  CHECK(s.options.seq_spec.max_speed_px_s == 200);
  CHECK(s.options.seq_spec.exposure_ms == 2);
  CHECK(s.options.seq_spec.hidden_spans.size() == 2);
  CHECK(s.options.options_seen.at(2) == "--fps");  // an alias is seen by its main name

  const Parsed r = parse({"--out", "d", "--rig-cameras", "3x2", "--field-mm", "4000x3000", "--k1", "-0.1",
                          "--chessboard", "7x5", "--square-mm", "30", "--board-poses", "4", "--width", "640"});
  INFO(r.error);
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.rig_mode());
  CHECK(r.options.rig_set.rig.cols == 3);
  CHECK(r.options.rig_set.rig.rows == 2);
  CHECK(r.options.rig_set.rig.field_x_mm == 4000);
  CHECK(r.options.rig_set.rig.k1 == -0.1);
  CHECK(r.options.rig_set.board.cols == 7);
  CHECK(r.options.rig_set.board.square_mm == 30);
  CHECK(r.options.rig_set.board_poses == 4);
}

TEST_CASE("mrt-render: bad values and combinations give one line", "[render][options]") {
  struct Case {
    std::vector<std::string> args;
    const char* error;
  };
  const std::vector<Case> cases = {
      {{"--frames", "0"}, "--frames '0': expects a frame count in 1..1000000"},
      {{"--width", "7"}, "--width '7': expects a width in px in 8..32768"},
      {{"--robots", "2.5"}, "--robots '2.5': expects a robot count in 0..100000"},
      {{"--radius", "1"}, "--radius '1': expects a radius in px in 2..1000"},
      {{"--bayer", "XX"}, "--bayer 'XX': expects GRBG, RGGB, BGGR or GBRG"},
      {{"--optics", "soft"}, "--optics 'soft': expects ideal, moderate or harsh"},
      {{"--gain", "1,2"}, "--gain '1,2': expects four comma-separated numbers, each in 0..16"},
      {{"--exposure", "1..0.5"}, "--exposure '1..0.5': expects a range LO..HI with LO <= HI"},
      {{"--distortion", "0.2"}, "--distortion '0.2': expects one value, four comma-separated values"},
      {{"--white-balance-gains", "1,1"}, "--white-balance-gains '1,1': expects 12 comma-separated numbers"},
      {{"--seed", "-1"}, "--seed '-1': expects a non-negative integer"},
      {{"--hide-robot", "1:2", "--sequence"}, "--hide-robot '1:2'"},
      {{"--chessboard", "2.5x3", "--rig-cameras", "2x2"}, "--chessboard '2.5x3': expects whole CxR inner corners"},
      {{"--rig-cameras", "0x2"}, "--rig-cameras '0x2': expects CxR (e.g. 2x2), each in 1..16"},
      {{"--rig-cameras", "5x4"}, "--rig-cameras wants CxR whole, at most 16 cameras"},
      {{"--fps", "30"}, "--fps needs --sequence"},
      {{"--frequency", "30"}, "--fps needs --sequence"},
      {{"--sequence", "--motion-blur", "3"}, "--sequence blurs markers along their velocity"},
      {{"--sequence", "--from-truth", "t.json"}, "--from-truth and --sequence do not go together"},
      {{"--overlap-mm", "100"}, "--overlap-mm needs --rig-cameras or --rig"},
      {{"--rig-cameras", "2x2", "--optics", "harsh"}, "--optics does not apply to --rig-cameras/--rig"},
      {{"--rig-cameras", "2x2", "--square-mm", "30"}, "--square-mm needs --chessboard"},
      {{"--rig-cameras", "2x2", "--rig", "r.yaml"}, "do not go together"},
      {{"--rig", "r.yaml", "--k1", "-0.1"}, "--k1 makes a rig"},
      {{"stray"}, "unexpected argument 'stray'"},
      {{"--nope"}, "unknown option '--nope'"},
      {{"--frames"}, "--frames needs a value"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"--out", "/tmp/mrt-render-options-test"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Parsed p = parse(args);
    INFO(c.args.front() << " -> " << p.error);
    CHECK(p.outcome == ParseOutcome::kError);
    CHECK(p.error.find(c.error) != std::string::npos);
    CHECK(p.error.find('\n') == std::string::npos);
  }
  CHECK_THAT(parse({"--frames", "2"}).error, Catch::Contains("--out DIR is required"));
}

TEST_CASE("mrt-render: --help and --version, and the ranges in the help", "[render][options]") {
  CHECK(parse({"--frames", "0", "-h"}).outcome == ParseOutcome::kError);  // in order: the bad value first
  CHECK(parse({"-h"}).outcome == ParseOutcome::kHelp);
  CHECK(parse({"--version"}).outcome == ParseOutcome::kVersion);
  const std::string h = mrt::render::render_help_text();
  for (const char* line : {"--frames N", "1..1000000", "--fps, --frequency F", "0.1..10000", "--rig-cameras CxR",
                           "GRBG|RGGB|BGGR|GBRG", "ideal|moderate|harsh", "0..0.15", "-h, --help", "--version"})
    CHECK_THAT(h, Catch::Contains(line));
}
