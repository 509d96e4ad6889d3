// Frames that push every limit: all marker-red, dense red noise, 1000
// robots. Each call must end in bounded time and memory, with a flag for
// what was cut (the reference design's Hough FIFO overflowed past ~125
// robots and said nothing).
#include <chrono>
#include <random>

#include "api/api_fixture.hpp"
#include "hardening_util.hpp"

using namespace mrt_test;

namespace {

// A mosaic whose every pixel reads as the given RGB after demosaicking.
std::vector<uint8_t> flat_mosaic(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  std::vector<uint8_t> m(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int c = mrt::render::bayer_channel(MRT_BAYER_GRBG, x, y);
      m[size_t(y) * w + x] = c == 0 ? r : c == 1 ? g : b;
    }
  return m;
}

// Every 2x2 Bayer cell at random either marker-red or floor-grey: the worst
// case for edges and centre votes.
std::vector<uint8_t> red_noise(int w, int h, uint64_t seed, int cell) {
  std::mt19937_64 rng(seed);
  std::vector<uint8_t> m(size_t(w) * h);
  for (int cy = 0; cy < h; cy += cell)
    for (int cx = 0; cx < w; cx += cell) {
      const bool red = rng() & 1;
      for (int y = cy; y < std::min(h, cy + cell); ++y)
        for (int x = cx; x < std::min(w, cx + cell); ++x) {
          const int c = mrt::render::bayer_channel(MRT_BAYER_GRBG, x, y);
          m[size_t(y) * w + x] = red ? (c == 0 ? 220 : 35) : 90;
        }
    }
  return m;
}

struct Outcome {
  mrt_status status;
  size_t count;
  mrt_frame_info info;
  double seconds;
  size_t rss_growth;
  std::vector<mrt_pose> poses;
};

Outcome run(const mrt_params& p, const std::vector<uint8_t>& frame, size_t capacity = 70000) {
  Tracker t = make_tracker(p);
  std::vector<mrt_pose> poses(capacity);
  Outcome o{};
  const size_t rss0 = hardening::rss_bytes();
  const auto t0 = std::chrono::steady_clock::now();
  o.status = mrt_track_frame(t.get(), frame.data(), frame.size(), poses.data(), poses.size(), &o.count, &o.info);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const size_t rss1 = hardening::rss_bytes();
  o.rss_growth = rss1 > rss0 ? rss1 - rss0 : 0;
  poses.resize(std::min(o.count, capacity));
  o.poses = std::move(poses);
  return o;
}

mrt_params params(int w, int h, mrt_detector d) {
  mrt_params p;
  mrt_params_default(&p);
  p.width = w;
  p.height = h;
  p.detector = d;
  return p;
}

}  // namespace

TEST_CASE("an all marker-red frame", "[hardening][saturation]") {
  const std::vector<uint8_t> red = flat_mosaic(1024, 1024, 220, 35, 35);
  for (mrt_detector d : {MRT_DETECTOR_CSW, MRT_DETECTOR_CHT}) {
    INFO("detector " << d);
    Outcome o = run(params(1024, 1024, d), red);
    INFO(mrt_last_error());
    CHECK(o.status == MRT_SUCCESS);
    // A uniform area has no ring edge: nothing there is a robot.
    CHECK(o.count == 0);
    CHECK(o.seconds < 30);
    CHECK(o.rss_growth < (512u << 20));
  }
}

TEST_CASE("dense red noise saturates the candidates with a flag", "[hardening][saturation]") {
  const std::vector<uint8_t> noise = red_noise(1024, 1024, 5, 2);
  for (mrt_detector d : {MRT_DETECTOR_CSW, MRT_DETECTOR_CHT}) {
    for (int max_candidates : {1024, 262144}) {
      INFO("detector " << d << ", max_candidates " << max_candidates);
      mrt_params p = params(1024, 1024, d);
      p.max_candidates = max_candidates;
      Outcome o = run(p, noise);
      INFO(mrt_last_error() << " candidates " << o.info.candidates << " clusters " << o.info.clusters);
      CHECK(o.status == MRT_SUCCESS);
      CHECK(o.seconds < 60);
      CHECK(o.rss_growth < (1024u << 20));
      CHECK(o.count <= size_t(p.max_robots));
      CHECK(o.info.robots == o.count);
      // The flag says so exactly when the detector found more than it kept.
      CHECK(((o.info.flags & MRT_FLAG_CANDIDATES_SATURATED) != 0) ==
            (o.info.candidates > uint32_t(max_candidates)));
      if (max_candidates == 1024) CHECK((o.info.flags & MRT_FLAG_CANDIDATES_SATURATED) != 0);
    }
  }
}

TEST_CASE("1000 robots: all found, none lost to a fixed-size buffer", "[hardening][saturation]") {
  // Red and blue rings, so the 64 ids of each colour repeat many times over.
  const hardening::Scene s = hardening::render_scene(4096, 4096, 1000, 11, 0.5);
  REQUIRE(s.truth.robots.size() == 1000);
  for (mrt_detector d : {MRT_DETECTOR_CSW, MRT_DETECTOR_CHT}) {
    INFO("detector " << d);
    mrt_params p = params(4096, 4096, d);
    p.num_colors = 2;
    p.unique_ids = 0;  // (the IDs repeat here)
    Outcome o = run(p, s.frame.mosaic, 2000);
    INFO(mrt_last_error() << " candidates " << o.info.candidates << " clusters " << o.info.clusters);
    REQUIRE(o.status == MRT_SUCCESS);
    CHECK(o.info.flags == 0);
    CHECK(o.seconds < 120);
    mrt::tools::Scorer scorer;
    const mrt::tools::FrameScore f = scorer.add_frame(s.truth, scored(o.poses));
    INFO("tp " << f.tp << " fp " << f.fp << " fn " << f.fn << " ids " << f.id_correct);
    // All found: every one of the 1000 truth robots matched, at its pose
    // and with its ID, not a count that 10 misses and a few strays could
    // make up.
    CHECK(f.tp == 1000);
    CHECK(f.fn == 0);
    CHECK(f.fp == 0);
    CHECK(f.id_correct == 1000);
    WorstError worst;
    worst.add(s.truth, scored(o.poses), f);
    INFO("worst robot: " << worst.pos_px << " px, " << worst.heading_deg << " deg");
    CHECK(worst.pos_px <= 1.0);
    CHECK(worst.heading_deg <= 5.0);

    // max_robots below the count: exactly max_robots, and the flag.
    p.max_robots = 300;
    Outcome cut = run(p, s.frame.mosaic, 2000);
    CHECK(cut.status == MRT_SUCCESS);
    CHECK(cut.count == 300);
    CHECK((cut.info.flags & MRT_FLAG_ROBOTS_TRUNCATED) != 0);
  }
}
