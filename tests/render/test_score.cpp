#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pose_score.hpp"
#include "test_util.hpp"

using mrt::tools::ScoredPose;
using mrt::tools::Scorer;
using mrt::tools::Truth;

namespace {

Truth truth_of(std::vector<mrt::tools::TruthRobot> robots, double radius = 10.0) {
  Truth t;
  t.width = t.height = 256;
  t.radius_px = radius;
  t.robots = std::move(robots);
  return t;
}

}  // namespace

TEST_CASE("scorer: perfect frame", "[score]") {
  Scorer s;
  auto fs = s.add_frame(truth_of({{1, 10, 10, 0.5, MRT_COLOR_RED}, {2, 50, 50, -1, MRT_COLOR_RED}}),
                        {{2, 50, 50, -1}, {1, 10, 10, 0.5}});
  CHECK(fs.tp == 2);
  CHECK(fs.fp == 0);
  CHECK(fs.fn == 0);
  auto sum = s.summary();
  CHECK(sum.precision == 100.0);
  CHECK(sum.recall == 100.0);
  CHECK(sum.id_accuracy == 100.0);
  CHECK(sum.pos_rms_px == 0.0);
  REQUIRE(sum.heading_rms_deg);
  CHECK(*sum.heading_rms_deg == 0.0);
}

TEST_CASE("scorer: missing, extra, too far, wrong id", "[score]") {
  Scorer s;
  // Frame 1: one hit 3-4-5 px off (R = 10: limit 5 px), one pose 5.1 px off
  // (a miss and a false positive), one extra.
  auto fs = s.add_frame(truth_of({{1, 10, 10, 0, MRT_COLOR_RED}, {2, 100, 100, 0, MRT_COLOR_RED}}),
                        {{7, 13, 14, 0}, {2, 105.1, 100, 0}, {3, 200, 200, 0}});
  CHECK(fs.tp == 1);
  CHECK(fs.fp == 2);
  CHECK(fs.fn == 1);
  CHECK(fs.id_correct == 0);
  // Frame 2: nothing reported at all for one robot.
  s.add_missing_frame(truth_of({{4, 30, 30, 0, MRT_COLOR_RED}}));
  // Frame 3: empty truth, no output: counts as perfect.
  s.add_frame(truth_of({}), {});
  auto sum = s.summary();
  CHECK(sum.frames == 3);
  CHECK(sum.tp == 1);
  CHECK(sum.fp == 2);
  CHECK(sum.fn == 2);
  CHECK(sum.precision == Approx(100.0 * (1.0 / 3 + 1 + 1) / 3));
  CHECK(sum.recall == Approx(100.0 * (0.5 + 0 + 1) / 3));
  CHECK(sum.pooled_precision == Approx(100.0 / 3));
  CHECK(sum.pooled_recall == Approx(100.0 / 3));
  CHECK(sum.id_accuracy == 0.0);
  CHECK(sum.pos_rms_px == Approx(5.0));
}

TEST_CASE("scorer: matching is one-to-one, nearest first", "[score]") {
  // Greedy nearest-first, as score.py does, not a maximum matching: B takes
  // P (1.5 px) and then neither A-P (2.5) nor B-Q (2.0) may match, although
  // A-P plus B-Q would have given two matches.
  auto m = mrt::tools::match_poses({{1, 0, 0, 0, MRT_COLOR_RED}, {2, 4, 0, 0, MRT_COLOR_RED}},
                                   {{1, 2.5, 0, 0}, {2, 6, 0, 0}}, 5.0);
  REQUIRE(m.size() == 1);
  CHECK(m[0].truth_index == 1);
  CHECK(m[0].pose_index == 0);
  CHECK(m[0].distance == Approx(1.5));
}

TEST_CASE("scorer: heading error wraps through pi", "[score]") {
  Scorer s;
  s.add_frame(truth_of({{1, 10, 10, M_PI - 0.01, MRT_COLOR_RED}, {2, 60, 60, 0, MRT_COLOR_RED}}),
              {{1, 10, 10, -M_PI + 0.01}, {2, 60, 60, 0, false}});
  auto sum = s.summary();
  REQUIRE(sum.heading_rms_deg);
  // Only the pose with a heading counts: 0.02 rad.
  CHECK(*sum.heading_rms_deg == Approx(0.02 * 180 / M_PI));
  Scorer none;
  none.add_frame(truth_of({{1, 10, 10, 0, MRT_COLOR_RED}}), {{1, 10, 10, 0, false}});
  CHECK_FALSE(none.summary().heading_rms_deg.has_value());
}

TEST_CASE("scorer agrees with shared/tools/score.py", "[score]") {
  const auto score_py = mrt_test::testdata_dir() / ".." / "tools" / "score.py";
  REQUIRE(std::filesystem::exists(score_py));
  mrt_test::ScratchDir dir("score");
  std::filesystem::create_directories(dir.path / "truth");
  // Three frames: partial hits, a wrapped heading, one frame never reported.
  std::vector<Truth> truths = {
      truth_of({{1, 10, 10, 3.1, MRT_COLOR_RED}, {2, 40, 40, 0.2, MRT_COLOR_RED}, {3, 90, 20, -2, MRT_COLOR_RED}}, 13.0),
      truth_of({{4, 100, 100, -3.1, MRT_COLOR_RED}, {5, 120, 100, 1.0, MRT_COLOR_RED}}, 13.0),
      truth_of({{6, 50, 50, 0, MRT_COLOR_RED}}, 13.0)};
  std::vector<std::vector<ScoredPose>> poses = {
      {{1, 11.5, 9, -3.0}, {9, 41, 42, 0.1}, {3, 200, 20, 0}},
      {{4, 101, 100, 3.1}, {5, 120, 103, 1.2, false}, {5, 121, 101, 1.1}},
      {}};
  std::ofstream lines(dir.file("poses.jsonl"));
  Scorer s;
  for (size_t f = 0; f < truths.size(); ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu", f);
    std::string err;
    REQUIRE(mrt::tools::write_truth((dir.path / "truth" / (std::string(name) + ".json")).string(), truths[f], err));
    if (f == 2) {
      s.add_missing_frame(truths[f]);
      continue;
    }
    nlohmann::json rec = {{"frame", f}, {"source", std::string(name) + ".pgm"}, {"robots", nlohmann::json::array()}};
    for (const auto& p : poses[f]) {
      nlohmann::json r = {{"id", p.id}, {"x", p.x}, {"y", p.y}};
      if (p.has_heading) r["heading"] = p.heading;
      rec["robots"].push_back(r);
    }
    lines << rec.dump() << "\n";
    s.add_frame(truths[f], poses[f]);
  }
  lines.close();
  const std::string cmd = "python3 '" + score_py.string() + "' '" + (dir.path / "truth").string() + "' '" +
                          dir.file("poses.jsonl") + "' > '" + dir.file("out.json") + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(dir.file("out.json"));
  nlohmann::json py = nlohmann::json::parse(in);
  auto sum = s.summary();
  // score.py rounds to 3 decimals.
  CHECK(sum.frames == py["frames"].get<int>());
  CHECK(sum.tp == py["tp"].get<int>());
  CHECK(sum.fp == py["fp"].get<int>());
  CHECK(sum.fn == py["fn"].get<int>());
  CHECK(sum.precision == Approx(py["precision"].get<double>()).margin(6e-4));
  CHECK(sum.recall == Approx(py["recall"].get<double>()).margin(6e-4));
  CHECK(sum.pooled_precision == Approx(py["pooled_precision"].get<double>()).margin(6e-4));
  CHECK(sum.pooled_recall == Approx(py["pooled_recall"].get<double>()).margin(6e-4));
  CHECK(sum.id_accuracy == Approx(py["id_accuracy"].get<double>()).margin(6e-4));
  CHECK(sum.pos_rms_px == Approx(py["pos_rms_px"].get<double>()).margin(6e-4));
  REQUIRE(sum.heading_rms_deg);
  CHECK(*sum.heading_rms_deg == Approx(py["heading_rms_deg"].get<double>()).margin(6e-4));
  CHECK(sum.tp == 4);  // guards against both sides agreeing on an empty result
}
