// End-to-end tests on frames from our own renderer (tools/render): robot
// counts 4..128, both detectors, both scales, two ring colours, camera seams
// through the four-tile call, a saturating clutter frame and a too-small
// pose array.
#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "api_fixture.hpp"
#include "marker_renderer.hpp"
#include "scene_truth.hpp"

using namespace mrt_test;

namespace {

struct Rendered {
  mrt::render::SceneSpec scene;
  mrt::render::RenderedFrame frame;
  mrt::tools::Truth truth;
};

Rendered render(int size, int robots, uint64_t seed, double blue_fraction = 0.0) {
  mrt::render::LayoutSpec l;
  l.width = l.height = size;
  l.robots = robots;
  l.seed = seed;
  l.blue_fraction = blue_fraction;
  Rendered r;
  r.scene = mrt::render::random_scene(l);
  r.scene.seed = seed;
  r.frame = mrt::render::render_scene(r.scene);
  r.truth = mrt::render::truth_from_scene(r.scene);
  return r;
}

mrt_params params_for(const Rendered &r) {
  mrt_params p;
  mrt_params_default(&p);
  p.width = r.frame.width;
  p.height = r.frame.height;
  p.bayer = r.scene.bayer;
  p.radius_px = float(r.scene.radius_px);
  return p;
}

// Scores `poses` against the frame's truth: counts at least `min_pct`, and
// the pose accuracy of ideal frames.
void check_poses(const mrt::tools::Truth &truth, const std::vector<mrt_pose> &poses, double min_pct,
                 double heading_rms_deg = 0.5) {
  mrt::tools::Scorer scorer;
  WorstError worst;
  const auto sp = scored(poses);
  worst.add(truth, sp, scorer.add_frame(truth, sp));
  const mrt::tools::Summary s = scorer.summary();
  INFO("P " << s.pooled_precision << " R " << s.pooled_recall << " ID " << s.id_accuracy << " fp " << s.fp
            << " fn " << s.fn);
  CHECK(s.pooled_precision >= min_pct);
  CHECK(s.pooled_recall >= min_pct);
  CHECK(s.id_accuracy >= min_pct);
  check_ideal_accuracy(s, worst, heading_rms_deg);
}

}  // namespace

TEST_CASE("rendered sets of 4..128 robots, both detectors and scales", "[golden][rendered]") {
  struct Set {
    int size, robots;
    double blue;
  };
  const Set sets[] = {{1024, 4, 0.0}, {1024, 16, 0.0}, {2048, 64, 0.0}, {2048, 128, 0.5}};
  for (const Set &set : sets) {
    const Rendered rr = render(set.size, set.robots, 1000 + set.robots, set.blue);
    for (mrt_detector det : {MRT_DETECTOR_CSW, MRT_DETECTOR_CHT}) {
      for (int down : {1, 0}) {
        INFO(set.robots << " robots " << (det == MRT_DETECTOR_CSW ? "CSW" : "CHT") << " downscale " << down);
        mrt_params p = params_for(rr);
        p.detector = det;
        p.downscale = down;
        if (set.blue > 0) p.num_colors = 2;
        Tracker t = make_tracker(p);
        check_poses(rr.truth, track(t.get(), rr.frame.mosaic), 99.9, set.robots < 16 ? 0.75 : 0.5);
      }
    }
  }
}

TEST_CASE("128 robots with two ring colours get ids 0..127", "[rendered]") {
  const Rendered r = render(2048, 128, 77, 0.5);
  mrt_params p = params_for(r);
  p.num_colors = 2;
  Tracker t = make_tracker(p);
  const auto poses = track(t.get(), r.frame.mosaic);
  int blue = 0;
  for (const auto &q : poses) {
    CHECK(q.id >= 0);
    CHECK(q.id < 128);
    CHECK((q.id >= 64) == (q.color == MRT_COLOR_BLUE));
    blue += q.color == MRT_COLOR_BLUE;
  }
  CHECK(blue > 32);
  check_poses(r.truth, poses, 99.9);
}

TEST_CASE("four camera tiles give the frame's poses, seam robots once", "[rendered][tiles]") {
  const Rendered r = render(2048, 64, 4242);
  mrt_params p = params_for(r);
  Tracker t = make_tracker(p);
  const auto whole = track(t.get(), r.frame.mosaic);

  // Cut the frame into four camera buffers with a padded stride, as a camera
  // driver would hand them over.
  const int tw = r.frame.width / 2, th = r.frame.height / 2;
  const size_t stride = size_t(tw) + 64;
  std::vector<std::vector<uint8_t>> tiles(4, std::vector<uint8_t>(stride * th, 0));
  for (int i = 0; i < 4; ++i)
    for (int y = 0; y < th; ++y)
      std::copy_n(&r.frame.mosaic[size_t((i >> 1) * th + y) * r.frame.width + (i & 1) * tw], tw,
                  &tiles[i][size_t(y) * stride]);
  const uint8_t *ptrs[4] = {tiles[0].data(), tiles[1].data(), tiles[2].data(), tiles[3].data()};
  std::vector<mrt_pose> poses(256);
  size_t n = 0;
  REQUIRE(mrt_track_tiles(t.get(), ptrs, stride, tiles[0].size(), poses.data(), poses.size(), &n, nullptr) ==
          MRT_SUCCESS);
  poses.resize(n);
  REQUIRE(poses.size() == whole.size());
  for (size_t i = 0; i < n; ++i) {
    CHECK(poses[i].id == whole[i].id);
    CHECK(poses[i].x == Approx(whole[i].x).margin(1e-3));
    CHECK(poses[i].y == Approx(whole[i].y).margin(1e-3));
  }
  // The layout puts robots on the seams; each is found once with its pose.
  int on_seam = 0;
  for (const auto &g : r.truth.robots)
    on_seam += std::abs(g.x - tw) < r.scene.radius_px || std::abs(g.y - th) < r.scene.radius_px;
  CHECK(on_seam >= 2);
  check_poses(r.truth, poses, 100.0);
}

TEST_CASE("a too-small pose array reports the count needed", "[rendered]") {
  const Rendered r = render(1024, 16, 5);
  mrt_params p = params_for(r);
  Tracker t = make_tracker(p);
  std::vector<mrt_pose> poses(4);
  size_t n = 0;
  CHECK(mrt_track_frame(t.get(), r.frame.mosaic.data(), r.frame.mosaic.size(), poses.data(), poses.size(), &n,
                        nullptr) == MRT_CAPACITY_TOO_SMALL);
  CHECK(n == 16);
  for (const auto &q : poses) CHECK(q.confidence > 0);
}

TEST_CASE("dense red clutter returns in bounded time with the saturation flag", "[saturation]") {
  // Speckled red everywhere: every speckle's outline is an edge, so the
  // detectors fire all over the frame.
  const int w = 1024, h = 1024;
  std::vector<uint8_t> frame(size_t(w) * h);
  std::mt19937 rng(3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool red = (rng() % 3) == 0;
      const bool red_site = (y % 2 == 0) && (x % 2 == 1);  // GRBG
      frame[size_t(y) * w + x] = red ? (red_site ? 220 : 40) : 90;
    }
  mrt_params p;
  mrt_params_default(&p);
  p.width = w;
  p.height = h;
  p.max_candidates = 4096;
  p.downscale = 0;
  Tracker t = make_tracker(p);
  mrt_frame_info info{};
  // Bounded time is meson's test timeout: a hang fails the suite.
  const auto poses = track(t.get(), frame, &info);
  CHECK((info.flags & MRT_FLAG_CANDIDATES_SATURATED) != 0);
  CHECK(info.candidates > 4096);
  CHECK(poses.size() <= size_t(p.max_robots));
  CHECK(poses.empty());  // noise holds no marker: nothing may be reported as one
}

namespace {

// Truth robots in the top-left camera tile, and how many of them a pose
// lies within 0.5 R of.
std::pair<int, int> top_left_found(const Rendered &r, const std::vector<mrt_pose> &poses) {
  int in_tile = 0, found = 0;
  for (const auto &robot : r.truth.robots) {
    if (robot.x >= r.frame.width / 2 || robot.y >= r.frame.height / 2) continue;
    ++in_tile;
    for (const auto &p : poses)
      if (std::hypot(p.x - robot.x, p.y - robot.y) <= 0.5 * r.scene.radius_px) {
        ++found;
        break;
      }
  }
  return {in_tile, found};
}

}  // namespace

TEST_CASE("a camera 30 % off in white balance loses its robots without white balance, keeps them with it",
          "[rendered][white-balance]") {
  // Camera 0 (top left) with R x 1.3, B x 0.7 (issue 11's +-30 %): its grey
  // floor turns red enough to pass the red range, and the ring edges drown.
  Rendered r;
  {
    mrt::render::LayoutSpec l;
    l.width = l.height = 2048;
    l.robots = 64;
    l.seed = 311;
    r.scene = mrt::render::random_scene(l);
    r.scene.seed = 311;
    r.scene.white_balance[0][0] = 1.3;
    r.scene.white_balance[0][2] = 0.7;
    r.frame = mrt::render::render_scene(r.scene);
    r.truth = mrt::render::truth_from_scene(r.scene);
  }
  mrt_params off = params_for(r);
  off.white_balance = 0;
  Tracker plain = make_tracker(off);
  mrt_frame_info info{};
  const auto unbalanced = track(plain.get(), r.frame.mosaic, &info);
  CHECK(info.white_balanced_regions == 0);
  const auto [in_tile, lost_found] = top_left_found(r, unbalanced);
  REQUIRE(in_tile >= 8);
  INFO("camera 0: " << in_tile << " robots, " << lost_found << " found without white balance");
  CHECK(lost_found <= in_tile / 2);

  Tracker balanced = make_tracker(params_for(r));
  const auto poses = track(balanced.get(), r.frame.mosaic, &info);
  CHECK(info.white_balanced_regions == 1);
  // The gains undo the camera's: R about 1 / 1.3, B about 1 / 0.7.
  CHECK(info.white_balance_gains[0] == Approx(1 / 1.3).epsilon(0.05));
  CHECK(info.white_balance_gains[1] == 1.0f);
  CHECK(info.white_balance_gains[2] == Approx(1 / 0.7).epsilon(0.05));
  const auto [tile_again, found] = top_left_found(r, poses);
  INFO("camera 0: " << found << " of " << tile_again << " found with white balance");
  CHECK(found == tile_again);
  mrt::tools::Scorer scorer;
  scorer.add_frame(r.truth, scored(poses));
  const mrt::tools::Summary s = scorer.summary();
  INFO("recall " << s.pooled_recall << " ID " << s.id_accuracy);
  CHECK(s.pooled_recall >= 99.0);
  CHECK(s.pooled_precision >= 99.0);
  CHECK(s.id_accuracy >= 95.0);
}

TEST_CASE("balanced cameras get gains 1: white balance on and off give the same poses", "[rendered][white-balance]") {
  const Rendered r = render(2048, 64, 1064);
  mrt_params off = params_for(r);
  off.white_balance = 0;
  Tracker plain = make_tracker(off), balanced = make_tracker(params_for(r));
  mrt_frame_info info{};
  const auto want = track(plain.get(), r.frame.mosaic);
  const auto got = track(balanced.get(), r.frame.mosaic, &info);
  CHECK(info.white_balanced_regions == 0);
  CHECK(info.white_balance_gains[0] == 1.0f);
  CHECK(info.white_balance_gains[2] == 1.0f);
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    INFO("pose " << i);
    CHECK(got[i].id == want[i].id);
    CHECK(got[i].x == want[i].x);
    CHECK(got[i].y == want[i].y);
    CHECK(std::memcmp(&got[i].heading, &want[i].heading, sizeof(float)) == 0);
  }
}
