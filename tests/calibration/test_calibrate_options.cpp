// mrt-calibrate's command line, table-tested: the command word, good values
// reaching CalibrateOptions, each command's own options, and one line for
// every bad value, missing option or wrong combination; nothing is run.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "calibrate_options.hpp"

using mrt::calibrate::CalibrateOptions;
using mrt::tools::ParseOutcome;

namespace {
ParseOutcome parse(std::vector<std::string> args, CalibrateOptions& o, std::string& error) {
  return mrt::calibrate::parse_calibrate_options(args, o, error);
}
}  // namespace

TEST_CASE("mrt-calibrate: intrinsics values reach the options", "[calibrate][options]") {
  CalibrateOptions o;
  std::string error;
  REQUIRE(parse({"intrinsics", "--rig", "rig.yaml", "--camera", "3", "--board=8x5", "--square-mm", "24.5", "--bayer",
                 "RGGB", "--fit-k3", "--marker-height-mm", "120", "--marker-radius-mm", "40", "a.pgm", "boards/"},
                o, error) == ParseOutcome::kRun);
  INFO(error);
  CHECK(o.command == "intrinsics");
  CHECK(o.rig_path == "rig.yaml");
  CHECK(o.out_path == "rig.yaml");  // --out defaults to --rig
  CHECK(o.camera == 3);
  CHECK(o.board.cols == 8);
  CHECK(o.board.rows == 5);
  CHECK(o.board.square_mm == 24.5);
  CHECK(o.bayer == MRT_BAYER_RGGB);
  CHECK(o.fit_k3);
  CHECK(o.marker_height_mm == 120);
  CHECK(o.marker_radius_mm == 40);
  CHECK(o.images == std::vector<std::string>{"a.pgm", "boards/"});
}

TEST_CASE("mrt-calibrate: extrinsics from robots or from points", "[calibrate][options]") {
  CalibrateOptions robots;
  std::string error;
  REQUIRE(parse({"extrinsics", "--rig", "rig.yaml", "--camera", "0", "--robots", "known.json", "--image", "f.pgm",
                 "--device", "cpu", "--camera-height-mm", "2500", "--out", "new.yaml"},
                robots, error) == ParseOutcome::kRun);
  INFO(error);
  CHECK(robots.command == "extrinsics");
  CHECK(robots.robots_path == "known.json");
  CHECK(robots.image_path == "f.pgm");
  CHECK(robots.device == "cpu");
  CHECK(robots.camera_height_mm == 2500);
  CHECK(robots.out_path == "new.yaml");
  CHECK(robots.images.empty());

  CalibrateOptions points;
  REQUIRE(parse({"extrinsics", "--rig", "rig.yaml", "--camera", "1", "--points", "p.json"}, points, error) ==
          ParseOutcome::kRun);
  CHECK(points.points_path == "p.json");
  CHECK(points.device == "pocl");  // the default
  CHECK(std::isnan(points.camera_height_mm));
}

TEST_CASE("mrt-calibrate: bad values, missing options and wrong combinations give one line",
          "[calibrate][options]") {
  const std::vector<std::string> in = {"intrinsics", "--rig", "r.yaml", "--camera", "0"};
  const std::vector<std::string> ex = {"extrinsics", "--rig", "r.yaml", "--camera", "0"};
  auto with = [](std::vector<std::string> base, std::vector<std::string> more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const std::vector<std::string> board = {"--board", "9x6", "--square-mm", "25", "a.pgm"};
  struct Case {
    std::vector<std::string> args;
    const char* error;
  };
  const std::vector<Case> cases = {
      {{}, "no command (intrinsics or extrinsics"},
      {{"calibrate"}, "unknown command 'calibrate'"},
      {{"--rig", "r.yaml"}, "unknown command '--rig'"},
      {{"intrinsics", "--camera", "0", "--board", "9x6", "--square-mm", "25", "a.pgm"}, "--rig FILE is required"},
      {{"intrinsics", "--rig", "r.yaml", "--board", "9x6", "--square-mm", "25", "a.pgm"}, "--camera ID is required"},
      {with(in, {"--camera", "256"}), "--camera '256': expects a camera id in 0..255"},
      {with(in, {"--camera", "1.5"}), "--camera '1.5'"},
      {with(in, {"--board", "1x6", "--square-mm", "25", "a.pgm"}), "--board '1x6': expects CxR inner corners"},
      {with(in, {"--board", "9x6x2", "--square-mm", "25", "a.pgm"}), "--board '9x6x2'"},
      {with(in, {"--board", "9x6", "--square-mm", "-3", "a.pgm"}), "--square-mm '-3': expects a side in mm in 0.1..10000"},
      {with(in, {"--square-mm", "25", "a.pgm"}), "--board CxR is required"},
      {with(in, {"--board", "9x6", "a.pgm"}), "--square-mm S is required"},
      {with(in, {"--board", "9x6", "--square-mm", "25"}), "no chessboard images given"},
      {with(in, with(board, {"--bayer", "XYZW"})), "--bayer 'XYZW': expects GRBG, RGGB, BGGR or GBRG"},
      {with(in, with(board, {"--marker-radius-mm", "0"})), "--marker-radius-mm '0': expects a radius in mm in 1..1000"},
      {with(in, with(board, {"--robots", "k.json"})), "--robots: not an option of intrinsics"},
      {with(in, with(board, {"--bogus", "1"})), "unknown option '--bogus'"},
      {with(in, with(board, {"--out"})), "--out needs a value"},
      {with(in, with(board, {"--fit-k3=1"})), "--fit-k3 takes no value"},
      {ex, "extrinsics needs one of --robots or --points"},
      {with(ex, {"--robots", "k.json", "--points", "p.json"}), "extrinsics needs one of --robots or --points"},
      {with(ex, {"--robots", "k.json"}), "--robots needs --image FRAME.pgm"},
      {with(ex, {"--points", "p.json", "--image", "f.pgm"}), "--image goes with --robots, not --points"},
      {with(ex, {"--points", "p.json", "--board", "9x6"}), "--board: not an option of extrinsics"},
      {with(ex, {"--points", "p.json", "--fit-k3"}), "--fit-k3: not an option of extrinsics"},
      {with(ex, {"--points", "p.json", "stray.pgm"}), "unexpected argument 'stray.pgm'"},
      {with(ex, {"--robots", "k.json", "--image", "f.pgm", "--camera-height-mm", "0"}),
       "--camera-height-mm '0': expects a height in mm in 1..1000000"},
  };
  for (const Case& c : cases) {
    CalibrateOptions o;
    std::string error;
    std::string cmd;
    for (const auto& a : c.args) cmd += a + " ";
    INFO(cmd << "-> " << error);
    CHECK(parse(c.args, o, error) == ParseOutcome::kError);
    INFO(error);
    CHECK(error.find(c.error) != std::string::npos);
    CHECK(error.find('\n') == std::string::npos);
  }
}

TEST_CASE("mrt-calibrate: --help and --version, and every option in the help", "[calibrate][options]") {
  CalibrateOptions o;
  std::string error;
  CHECK(parse({"-h"}, o, error) == ParseOutcome::kHelp);
  CHECK(parse({"--help"}, o, error) == ParseOutcome::kHelp);
  CHECK(parse({"intrinsics", "--rig", "r.yaml", "--help"}, o, error) == ParseOutcome::kHelp);
  CHECK(parse({"--version"}, o, error) == ParseOutcome::kVersion);
  const std::string h = mrt::calibrate::calibrate_help_text();
  for (const char* line :
       {"usage: mrt-calibrate intrinsics", "--rig RIG.yaml", "--camera ID", "0..255", "--out FILE", "--bayer P",
        "--board CxR", "--square-mm S", "0.1..10000", "--fit-k3", "--marker-height-mm H", "--marker-radius-mm R",
        "--robots KNOWN.json", "--image FRAME.pgm", "--device SPEC", "--camera-height-mm H", "1..1000000",
        "--points POINTS.json", "-h, --help", "--version", "Exit status"})
    CHECK_THAT(h, Catch::Contains(line));
}
