#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "test_util.hpp"
#include "truth_json.hpp"

using mrt::tools::Truth;

TEST_CASE("truth JSON round trip", "[truth]") {
  mrt_test::ScratchDir dir("truth");
  Truth t;
  t.width = 1024;
  t.height = 512;
  t.bayer = MRT_BAYER_BGGR;
  t.radius_px = 17.5;
  t.robots = {{5, 812.25, 100.5, 1.5708, MRT_COLOR_RED}, {63, 1.0001, 2.5, -3.14159, MRT_COLOR_BLUE}};
  std::string err;
  REQUIRE(mrt::tools::write_truth(dir.file("t.json"), t, err));
  Truth r;
  REQUIRE(mrt::tools::read_truth(dir.file("t.json"), r, err));
  CHECK(r.width == 1024);
  CHECK(r.height == 512);
  CHECK(r.bayer == MRT_BAYER_BGGR);
  CHECK(r.radius_px == 17.5);
  REQUIRE(r.robots.size() == 2);
  CHECK(r.robots[0].id == 5);
  CHECK(r.robots[0].x == 812.25);
  CHECK(r.robots[0].heading == 1.5708);
  CHECK(r.robots[1].id == 63);
  CHECK(r.robots[1].x == 1.0001);
  CHECK(r.robots[1].color == MRT_COLOR_BLUE);
}

TEST_CASE("truth is written in MARKER.md's layout", "[truth]") {
  Truth t;
  t.width = 2048;
  t.height = 2048;
  t.radius_px = 13.0;
  t.robots = {{5, 812.25, 100.5, 1.5708, MRT_COLOR_RED}};
  CHECK(mrt::tools::format_truth(t) ==
        "{\"width\": 2048, \"height\": 2048, \"bayer\": \"GRBG\", \"radius_px\": 13.0, \"robots\": "
        "[{\"id\": 5, \"x\": 812.25, \"y\": 100.5, \"heading\": 1.5708, \"color\": \"red\"}]}");
}

TEST_CASE("the shared truth files re-serialise byte for byte", "[truth]") {
  for (const char* set : {"small16", "arena64", "rggb-r17", "seq16"}) {
    const auto p = mrt_test::testdata_dir() / set / "000000.json";
    INFO(p);
    Truth t;
    std::string err;
    REQUIRE(mrt::tools::read_truth(p.string(), t, err));
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    CHECK(mrt::tools::format_truth(t) == text);
  }
}

TEST_CASE("bad truth JSON fails with a message naming the problem", "[truth]") {
  const std::string head = "{\"width\": 64, \"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 13.0, \"robots\": ";
  struct Case {
    std::string text;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {"", "not valid JSON"},
      {"{\"width\": 64,", "not valid JSON"},
      {"[1, 2]", "not a JSON object"},
      {"{\"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 13, \"robots\": []}", "width"},
      {"{\"width\": -3, \"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 13, \"robots\": []}", "width"},
      {"{\"width\": 6.5, \"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 13, \"robots\": []}", "width"},
      {"{\"width\": 64, \"height\": 64, \"bayer\": \"XXXX\", \"radius_px\": 13, \"robots\": []}", "bayer"},
      {"{\"width\": 64, \"height\": 64, \"bayer\": 3, \"radius_px\": 13, \"robots\": []}", "bayer"},
      {"{\"width\": 64, \"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 0, \"robots\": []}", "radius_px"},
      {head + "{}}", "robots"},
      {head + "[3]}", "robot 0"},
      {head + "[{\"id\": 128, \"x\": 1, \"y\": 1, \"heading\": 0}]}", "id"},
      {head + "[{\"id\": 1, \"x\": \"1\", \"y\": 1, \"heading\": 0}]}", "\"x\""},
      {head + "[{\"id\": 1, \"x\": 1, \"y\": 1}]}", "heading"},
      {head + "[{\"id\": 1, \"x\": 1, \"y\": 1, \"heading\": 0, \"color\": \"green\"}]}", "color"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    Truth t;
    t.width = 7;
    std::string err;
    CHECK_FALSE(mrt::tools::parse_truth(c.text, t, err));
    CHECK(err.find(c.expect) != std::string::npos);
    CHECK(t.width == 7);
  }
  Truth t;
  std::string err;
  CHECK_FALSE(mrt::tools::read_truth("/nonexistent/x.json", t, err));
  CHECK(err.find("cannot open") != std::string::npos);
}

TEST_CASE("write_truth refuses numbers JSON cannot hold", "[truth]") {
  mrt_test::ScratchDir dir("truthw");
  Truth t;
  t.width = t.height = 64;
  t.robots = {{1, std::nan(""), 1, 0, MRT_COLOR_RED}};
  std::string err;
  CHECK_FALSE(mrt::tools::write_truth(dir.file("t.json"), t, err));
  CHECK_FALSE(std::filesystem::exists(dir.file("t.json")));
}

TEST_CASE("truth: the optional per-robot radius is read and written, absent stays absent",
          "[truth]") {
  Truth t;
  t.width = t.height = 64;
  t.robots = {{5, 10.5, 20.25, 0.5, MRT_COLOR_RED}, {6, 30, 40, -1, MRT_COLOR_BLUE}};
  t.robots[0].radius = 12.3456;
  const std::string text = mrt::tools::format_truth(t);
  CHECK(text.find("\"color\": \"red\", \"radius\": 12.3456}") != std::string::npos);
  CHECK(text.find("\"color\": \"blue\"}") != std::string::npos);  // no key for the unknown one
  Truth r;
  std::string err;
  REQUIRE(mrt::tools::parse_truth(text, r, err));
  REQUIRE(r.robots.size() == 2);
  REQUIRE(r.robots[0].radius.has_value());
  CHECK(*r.robots[0].radius == 12.3456);
  CHECK_FALSE(r.robots[1].radius.has_value());
  CHECK(mrt::tools::format_truth(r) == text);

  const std::string head = "{\"width\": 64, \"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 13.0, \"robots\": ";
  for (const char* bad : {"0", "-2", "\"12\"", "null"}) {
    INFO(bad);
    CHECK_FALSE(mrt::tools::parse_truth(
        head + "[{\"id\": 1, \"x\": 1, \"y\": 1, \"heading\": 0, \"radius\": " + bad + "}]}", r, err));
    CHECK(err.find("radius") != std::string::npos);
  }
  mrt_test::ScratchDir dir("truthr");
  t.robots[1].radius = std::nan("");
  CHECK_FALSE(mrt::tools::write_truth(dir.file("t.json"), t, err));
}

TEST_CASE("truth: sequence keys (fps, vx, vy, visible) are read and written, absent stays absent",
          "[truth][sequence]") {
  Truth t;
  t.width = t.height = 64;
  t.fps = 30.0;
  t.robots = {{5, 10.5, 20.25, 0.5, MRT_COLOR_RED}, {6, 30, 40, -1, MRT_COLOR_BLUE}};
  t.robots[0].vx = -194.548;
  t.robots[0].vy = 259.023;
  t.robots[0].visible = false;
  const std::string text = mrt::tools::format_truth(t);
  CHECK(text.find("\"radius_px\": 13.0, \"fps\": 30.0, \"robots\"") != std::string::npos);
  CHECK(text.find("\"color\": \"red\", \"vx\": -194.548, \"vy\": 259.023, \"visible\": false}") !=
        std::string::npos);
  CHECK(text.find("\"color\": \"blue\"}") != std::string::npos);
  Truth r;
  std::string err;
  REQUIRE(mrt::tools::parse_truth(text, r, err));
  REQUIRE(r.fps.has_value());
  CHECK(*r.fps == 30.0);
  REQUIRE(r.robots.size() == 2);
  CHECK(r.robots[0].vx == -194.548);
  CHECK(r.robots[0].vy == 259.023);
  CHECK(r.robots[0].visible == false);
  CHECK_FALSE(r.robots[1].vx.has_value());
  CHECK_FALSE(r.robots[1].visible.has_value());
  CHECK(mrt::tools::format_truth(r) == text);

  const std::string head = "{\"width\": 64, \"height\": 64, \"bayer\": \"GRBG\", \"radius_px\": 13.0, ";
  const std::string robot = "{\"id\": 1, \"x\": 1, \"y\": 1, \"heading\": 0";
  struct Case {
    std::string text;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {head + "\"fps\": 0, \"robots\": []}", "fps"},
      {head + "\"fps\": \"30\", \"robots\": []}", "fps"},
      {head + "\"robots\": [" + robot + ", \"vx\": 1}]}", "vy"},
      {head + "\"robots\": [" + robot + ", \"vx\": 1, \"vy\": null}]}", "vy"},
      {head + "\"robots\": [" + robot + ", \"visible\": 1}]}", "visible"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    CHECK_FALSE(mrt::tools::parse_truth(c.text, r, err));
    CHECK(err.find(c.expect) != std::string::npos);
  }
  mrt_test::ScratchDir dir("truths");
  t.robots[1].vx = 1.0;  // without vy
  CHECK_FALSE(mrt::tools::write_truth(dir.file("t.json"), t, err));
  t.robots[1].vy = std::nan("");
  CHECK_FALSE(mrt::tools::write_truth(dir.file("t.json"), t, err));
}
