#include <catch2/catch.hpp>

#include <sstream>

#include "replay_options.hpp"

using namespace mrt::replay;

namespace {
ParseResult parse(std::vector<std::string> args) { return parse_replay_options(args); }
}  // namespace

TEST_CASE("no options keeps the library defaults", "[replay][options]") {
  ParseResult r = parse({"frames/"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  mrt_params d;
  mrt_params_default(&d);
  CHECK(r.options.inputs == std::vector<std::string>{"frames/"});
  CHECK(r.options.tracker.params.radius_px == d.radius_px);
  CHECK(r.options.tracker.params.bayer == d.bayer);
  CHECK(r.options.tracker.params.num_colors == d.num_colors);
  CHECK(r.options.tracker.params.detector == d.detector);
  CHECK(r.options.tracker.params.votes == d.votes);
  CHECK(r.options.tracker.params.downscale == d.downscale);
  CHECK(r.options.tracker.params.sobel_threshold == d.sobel_threshold);
  CHECK(r.options.tracker.params.decode_threads == d.decode_threads);
  CHECK(r.options.tracker.params.radius_min_px == d.radius_min_px);
  CHECK(r.options.tracker.params.radius_max_px == d.radius_max_px);
  CHECK(r.options.tracker.device.empty());
  CHECK(r.options.output.empty());
  CHECK_FALSE(r.options.explain);
  CHECK_FALSE(r.options.csv);
  CHECK_FALSE(r.options.tiles);
  CHECK_FALSE(r.options.quiet);
}

TEST_CASE("every tracker option reaches mrt_params", "[replay][options]") {
  ParseResult r = parse({"--radius", "17", "--bayer", "rggb", "--colors=red,blue", "--detector",
                         "cht", "--votes", "32", "--no-downscale", "--device", "pocl",
                         "--sobel-threshold", "40", "--threads", "3", "--repeated-ids", "--no-white-balance",
                         "--white-balance-grid", "3x1", "in"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  const mrt_params& p = r.options.tracker.params;
  CHECK(p.radius_px == 17.0f);
  CHECK(p.bayer == MRT_BAYER_RGGB);
  CHECK(p.num_colors == 2);
  CHECK(p.detector == MRT_DETECTOR_CHT);
  CHECK(p.votes == 32);
  CHECK(p.downscale == 0);
  CHECK(p.sobel_threshold == 40);
  CHECK(p.decode_threads == 3);
  CHECK(p.unique_ids == 0);
  CHECK(p.white_balance == 0);
  CHECK(p.white_balance_cols == 3);
  CHECK(p.white_balance_rows == 1);
  CHECK(r.options.tracker.device == "pocl");
  CHECK(parse({"in"}).options.tracker.params.white_balance == 1);
  for (const char* bad : {"2", "0x2", "2x17", "axb", "2x"}) {
    INFO(bad);
    const ParseResult e = parse({"--white-balance-grid", bad, "in"});
    CHECK(e.outcome == ParseOutcome::kError);
    CHECK_THAT(e.error, Catch::Contains("--white-balance-grid") && Catch::Contains("COLSxROWS"));
  }
  CHECK(parse({"in"}).options.tracker.params.unique_ids == 1);
}

TEST_CASE("the radius options: a range, and 0 for the library's choice", "[replay][options]") {
  ParseResult r = parse({"--radius", "15", "--radius-min", "11.5", "--radius-max=19", "in"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.tracker.params.radius_px == 15.0f);
  CHECK(r.options.tracker.params.radius_min_px == 11.5f);
  CHECK(r.options.tracker.params.radius_max_px == 19.0f);

  // 0 = estimate the radius from the frames; 0 = the default range around it.
  r = parse({"--radius", "0", "--radius-min", "0", "--radius-max", "0", "in"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.tracker.params.radius_px == 0.0f);
  CHECK(r.options.tracker.params.radius_min_px == 0.0f);
  CHECK(r.options.tracker.params.radius_max_px == 0.0f);

  // An estimated radius may be bounded from one side only.
  r = parse({"--radius", "0", "--radius-max", "30", "in"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.tracker.params.radius_max_px == 30.0f);
}

TEST_CASE("--explain draws on the overlay", "[replay][options]") {
  ParseResult r = parse({"--overlay", "ov", "--explain", "in"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.explain);
  r = parse({"--explain", "in"});
  CHECK(r.outcome == ParseOutcome::kError);
  CHECK_THAT(r.error, Catch::Contains("--explain needs --overlay"));
}

TEST_CASE("output options", "[replay][options]") {
  ParseResult r =
      parse({"a", "--output", "o.json", "--csv", "--overlay", "ov", "--overlay-crop",
             "10,20,300,200", "--truth", "t", "--truth-json", "s.json", "--quiet", "b"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.inputs == std::vector<std::string>{"a", "b"});
  CHECK(r.options.output == "o.json");
  CHECK(r.options.csv);
  CHECK(r.options.overlay == "ov");
  REQUIRE(r.options.overlay_crop);
  CHECK(r.options.overlay_crop->x == 10);
  CHECK(r.options.overlay_crop->y == 20);
  CHECK(r.options.overlay_crop->width == 300);
  CHECK(r.options.overlay_crop->height == 200);
  CHECK(r.options.truth_dir == "t");
  CHECK(r.options.truth_json == "s.json");
  CHECK(r.options.quiet);
}

TEST_CASE("--track and --fps", "[replay][options]") {
  ParseResult r = parse({"x"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK_FALSE(r.options.track);
  CHECK(r.options.fps == 30);
  mrt_filter_params d;
  mrt_filter_params_default(&d);
  CHECK(r.options.filter.max_speed == d.max_speed);
  CHECK(r.options.filter.coast_s == d.coast_s);
  r = parse({"--track", "--fps", "59.94", "x"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.track);
  CHECK(r.options.fps == Approx(59.94));
}

TEST_CASE("--tiles needs four inputs", "[replay][options]") {
  CHECK(parse({"--tiles", "a", "b", "c", "d"}).outcome == ParseOutcome::kRun);
  ParseResult r = parse({"--tiles", "a", "b", "c"});
  CHECK(r.outcome == ParseOutcome::kError);
  CHECK_THAT(r.error, Catch::Contains("four"));
}

TEST_CASE("bad command lines give one reason", "[replay][options]") {
  struct Case {
    std::vector<std::string> args;
    const char* says;
  } cases[] = {
      {{}, "no INPUT"},
      {{"--frobnicate", "x"}, "unknown option '--frobnicate'"},
      {{"--bayer", "XYZW", "x"}, "GRBG, RGGB, BGGR or GBRG"},
      {{"--votes", "24", "x"}, "16 or 32"},
      {{"--votes", "16x", "x"}, "16 or 32"},
      {{"--radius", "-3", "x"}, "expects a radius"},
      // The library's range (MRT_RADIUS_MIN_PX..MRT_RADIUS_MAX_PX), not a wider one of its own.
      {{"--radius", "3.9", "x"}, "expects a radius in px (4..200)"},
      {{"--radius", "201", "x"}, "expects a radius in px (4..200)"},
      {{"--radius", "", "x"}, "expects a radius"},
      {{"--radius", "2", "x"}, "or 0 to estimate it"},
      {{"--radius", "nan", "x"}, "expects a radius"},
      {{"--radius-min", "3", "x"}, "--radius-min '3': expects a radius in px (4..200), or 0"},
      {{"--radius-min", "-1", "x"}, "--radius-min '-1'"},
      {{"--radius-max", "250", "x"}, "--radius-max '250': expects a radius in px (4..200)"},
      {{"--radius-max", "12px", "x"}, "--radius-max '12px'"},
      {{"--radius-min", "20", "--radius-max", "15", "x"}, "--radius-min 20 is above --radius-max 15"},
      // The range must hold --radius, whether it is given or 0.75 / 1.25 x R.
      {{"--radius", "13", "--radius-min", "14", "x"}, "--radius 13 lies outside the radius range 14..16.25"},
      {{"--radius", "13", "--radius-max", "12", "x"}, "--radius 13 lies outside the radius range 8.84..12"},
      {{"--explain", "x"}, "--explain needs --overlay"},
      {{"--colors", "green", "x"}, "red,blue"},
      {{"--detector", "sift", "x"}, "csw"},
      {{"--sobel-threshold", "0", "x"}, "1..255"},
      {{"--threads", "many", "x"}, "0..256"},
      {{"--threads", "300", "x"}, "0..256"},
      {{"--inflight", "0", "x"}, "1..8"},
      {{"--inflight", "9", "x"}, "1..8"},
      {{"--overlay-crop", "1,2,3", "--overlay", "o", "x"}, "X,Y,W,H"},
      {{"--overlay-crop", "1,2,3,4", "x"}, "needs --overlay"},
      {{"--truth-json", "s", "x"}, "needs --truth"},
      {{"x", "--radius"}, "needs a value"},
      {{"--csv=yes", "x"}, "takes no value"},
      {{"--fps", "0", "--track", "x"}, "--fps '0': expects frames per second"},
      {{"--fps", "-30", "x"}, "expects frames per second"},
      {{"--fps", "fast", "x"}, "expects frames per second"},
      {{"--track=1", "x"}, "takes no value"},
  };
  for (const Case& c : cases) {
    ParseResult r = parse(c.args);
    INFO("args: " << Catch::Detail::stringify(c.args));
    CHECK(r.outcome == ParseOutcome::kError);
    CHECK_THAT(r.error, Catch::Contains(c.says));
    CHECK(r.error.find('\n') == std::string::npos);
  }
}

TEST_CASE("help and version win over the rest", "[replay][options]") {
  CHECK(parse({"--help"}).outcome == ParseOutcome::kHelp);
  CHECK(parse({"-h", "--bogus"}).outcome == ParseOutcome::kHelp);
  CHECK(parse({"--version"}).outcome == ParseOutcome::kVersion);
}

TEST_CASE("after -- everything is an input", "[replay][options]") {
  ParseResult r = parse({"--", "--odd-name", "-x"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.inputs == std::vector<std::string>{"--odd-name", "-x"});
}

TEST_CASE("help lists the library defaults", "[replay][options]") {
  mrt_params d;
  mrt_params_default(&d);
  const std::string h = replay_help_text();
  CHECK_THAT(h, Catch::Contains("Usage: mrt-replay"));
  CHECK_THAT(h, Catch::Contains(std::string("[") + mrt_bayer_name(d.bayer) + "]"));
  CHECK_THAT(h, Catch::Contains("[" + std::to_string(d.votes) + "]"));
  CHECK_THAT(h, Catch::Contains("[" + std::to_string(d.sobel_threshold) + "]"));
  CHECK_THAT(h, Catch::Contains("or 0: estimated from the first frame"));
  CHECK_THAT(h, Catch::Contains("--radius-min PX       smallest ring radius reported, 4..200, 0 = 0.68 x R"));
  CHECK_THAT(h, Catch::Contains("--radius-max PX       largest ring radius reported, 4..200, 0 = 1.25 x R"));
  for (const char* opt : {"--radius", "--radius-min", "--radius-max", "--explain", "--bayer", "--colors", "--detector", "--votes",
                          "--no-downscale", "--repeated-ids", "--no-white-balance", "--white-balance-grid", "--device", "--sobel-threshold", "--threads", "--inflight", "--tiles",
                          "--output", "--csv", "--overlay", "--truth", "--truth-json", "--quiet"})
    CHECK_THAT(h, Catch::Contains(opt));
}

TEST_CASE("help prints each number's range from its check, within 80 columns", "[replay][options]") {
  const std::string h = replay_help_text();
  CHECK_THAT(h, Catch::Contains("--inflight K          frames tracked at once (1..8)"));
  CHECK_THAT(h, Catch::Contains("--fps F               the frames' rate, > 0 and <= 100000"));
  CHECK_THAT(h, Catch::Contains("--sobel-threshold N   edge threshold 1..255"));
  CHECK_THAT(h, Catch::Contains("--white-balance-grid CxR") && Catch::Contains("1..16 each"));
  CHECK_THAT(h, Catch::Contains("-h, --help, --version"));
  std::istringstream lines(h);
  for (std::string line; std::getline(lines, line);) {
    INFO(line);
    CHECK(line.size() <= 80);
  }
}
