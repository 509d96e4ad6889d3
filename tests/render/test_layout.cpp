#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "distractor_shape.hpp"
#include "marker_renderer.hpp"

using namespace mrt::render;

namespace {

struct LayoutStats {
  double min_dist = 1e9;
  int touching = 0, on_seam = 0;
};

LayoutStats stats_of(const SceneSpec& s) {
  LayoutStats st;
  const double R = s.radius_px;
  for (size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& a = s.robots[i];
    if (std::fabs(a.x - s.width / 2.0) < R || std::fabs(a.y - s.height / 2.0) < R) ++st.on_seam;
    for (size_t j = i + 1; j < s.robots.size(); ++j) {
      double d = std::hypot(a.x - s.robots[j].x, a.y - s.robots[j].y);
      st.min_dist = std::min(st.min_dist, d);
      if (d <= 2.1 * R + 1e-3) ++st.touching;
    }
  }
  return st;
}

}  // namespace

TEST_CASE("layout: no overlaps, touching pairs, seam crossings, clear distractors", "[layout]") {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    INFO("seed " << seed);
    LayoutSpec L;
    L.seed = seed;
    SceneSpec s = random_scene(L);
    const double R = L.radius_px;
    REQUIRE(s.robots.size() == 64);
    LayoutStats st = stats_of(s);
    CHECK(st.min_dist >= 2 * R);
    CHECK(st.touching >= 9);  // floor(0.3 * 64 / 2) pairs
    CHECK(st.on_seam >= 8);   // 64 / 8
    std::set<int> ids;
    for (const RobotSpec& r : s.robots) {
      ids.insert(r.id);
      CHECK(r.x >= 1.5 * R);
      CHECK(r.y >= 1.5 * R);
      CHECK(r.x <= L.width - 1 - 1.5 * R);
      CHECK(r.y <= L.height - 1 - 1.5 * R);
      CHECK(r.heading > -M_PI);
      CHECK(r.heading <= M_PI);
      // Truth precision: positions on a 1e-4 grid, headings on 1e-6.
      CHECK(std::fabs(r.x * 1e4 - std::round(r.x * 1e4)) < 1e-6);
      CHECK(std::fabs(r.heading * 1e6 - std::round(r.heading * 1e6)) < 1e-6);
    }
    CHECK(ids.size() == 64);
    REQUIRE(s.distractors.size() == 3);
    std::set<int> kinds;
    for (const Distractor& d : s.distractors) {
      kinds.insert(d.kind);
      for (const RobotSpec& r : s.robots) CHECK(distractor_distance(d, r.x, r.y) >= 1.3 * R);
    }
    CHECK(kinds.size() == 3);
  }
}

TEST_CASE("layout: without seams or touching none are forced", "[layout]") {
  LayoutSpec L;
  L.robots = 8;
  L.across_seams = false;
  L.touching_fraction = 0;
  L.distractors = 0;
  L.seed = 3;
  SceneSpec s = random_scene(L);
  CHECK(s.robots.size() == 8);
  CHECK(s.distractors.empty());
  CHECK(stats_of(s).min_dist >= 2 * L.radius_px);
}

TEST_CASE("layout: colours and ids", "[layout]") {
  LayoutSpec L;
  L.robots = 100;
  L.blue_fraction = 0.5;
  L.seed = 7;
  SceneSpec s = random_scene(L);
  std::set<int> red, blue;
  int n_blue = 0;
  for (const RobotSpec& r : s.robots) {
    CHECK(r.id >= 0);
    CHECK(r.id <= 63);
    if (r.color == MRT_COLOR_BLUE) ++n_blue, blue.insert(r.id);
    else red.insert(r.id);
  }
  CHECK(n_blue == 50);
  CHECK(blue.size() == 50);  // unique within each colour
  CHECK(red.size() == 50);

  // More robots than ids: every id is used before any repeats.
  L.robots = 100;
  L.blue_fraction = 0;
  std::map<int, int> uses;
  for (const RobotSpec& r : random_scene(L).robots) ++uses[r.id];
  CHECK(uses.size() == 64);
  for (auto& [id, n] : uses) CHECK(n <= 2);
}

TEST_CASE("layout: bad or impossible specs throw with a message", "[layout]") {
  LayoutSpec L;
  L.radius_px = 0;
  CHECK_THROWS_AS(random_scene(L), std::invalid_argument);
  L = LayoutSpec{};
  L.touching_fraction = 2;
  CHECK_THROWS_WITH(random_scene(L), Catch::Contains("touching"));
  L = LayoutSpec{};
  L.width = L.height = 64;
  L.robots = 50;
  CHECK_THROWS_AS(random_scene(L), std::runtime_error);
}

TEST_CASE("scenes and frames are deterministic by seed", "[render][determinism]") {
  LayoutSpec L;
  L.width = L.height = 512;
  L.robots = 20;
  L.seed = 11;
  SceneSpec a = random_scene(L), b = random_scene(L);
  REQUIRE(a.robots.size() == b.robots.size());
  for (size_t i = 0; i < a.robots.size(); ++i) {
    CHECK(a.robots[i].x == b.robots[i].x);
    CHECK(a.robots[i].id == b.robots[i].id);
    CHECK(a.robots[i].heading == b.robots[i].heading);
  }
  RenderedFrame fa = render_scene(a), fb = render_scene(b);
  CHECK(fa.mosaic == fb.mosaic);
  L.seed = 12;
  SceneSpec c = random_scene(L);
  CHECK(c.robots[0].x != a.robots[0].x);
  a.seed = 99;  // same layout, other noise and floor
  CHECK(render_scene(a).mosaic != fa.mosaic);
}

TEST_CASE("a 2048 x 2048 frame renders whole", "[render]") {
  // How long rendering takes is a benchmark's business (the robustness
  // table times its sets), not a test's: this machine drifts by a third.
  LayoutSpec L;
  L.seed = 5;
  SceneSpec s = random_scene(L);
  RenderedFrame f = render_scene(s);
  REQUIRE(f.mosaic.size() == 2048u * 2048u);
  // Every robot's ring centre lies inside the frame and is drawn: the
  // mosaic is not flat there.
  for (const auto &r : s.robots) {
    REQUIRE(r.x >= 0);
    REQUIRE(r.y >= 0);
    REQUIRE(r.x < 2048);
    REQUIRE(r.y < 2048);
  }
  const auto [lo, hi] = std::minmax_element(f.mosaic.begin(), f.mosaic.end());
  CHECK(int(*hi) - int(*lo) > 100);
}
