// The multi-threaded decode (src/decode/decode_all.cpp) without OpenCL, so
// ThreadSanitizer can watch it (PoCL's own threads are not instrumented and
// only bury the report): any thread count gives the single-threaded result,
// and several decodes of one shared mosaic may run at once.
#include <catch2/catch.hpp>
#include <opencv2/core/utility.hpp>

#include <atomic>
#include <random>
#include <stdexcept>
#include <thread>

#include "decode/decode_all.hpp"
#include "marker_renderer.hpp"
#include "scene_layout.hpp"

using namespace mrt::decode;

namespace {

struct Setup {
  mrt::render::SceneSpec scene;
  mrt::render::RenderedFrame frame;
  std::vector<Cluster> clusters;
};

Setup make_setup() {
  mrt::render::LayoutSpec l;
  l.width = l.height = 768;
  l.robots = 48;
  l.distractors = 4;
  l.blue_fraction = 0.3;
  l.seed = 21;
  Setup s;
  s.scene = mrt::render::random_scene(l);
  s.frame = mrt::render::render_scene(s.scene);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> jitter(-1.5f, 1.5f);
  for (const auto& r : s.scene.robots) {
    Cluster c{};
    c.x = float(r.x) + jitter(rng);
    c.y = float(r.y) + jitter(rng);
    c.color = r.color == MRT_COLOR_BLUE ? 1 : 0;
    c.support = c.score_sum = 1;
    s.clusters.push_back(c);
  }
  // Clusters on distractors and on bare floor must be rejected on every thread.
  for (const auto& d : s.scene.distractors) s.clusters.push_back(Cluster{float(d.x), float(d.y), 0, 1, 1});
  s.clusters.push_back(Cluster{5.0f, 5.0f, 0, 1, 1});
  return s;
}

void check_same(const std::vector<DecodedPose>& a, const std::vector<DecodedPose>& b) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].id == b[i].id);
    CHECK(a[i].x == b[i].x);
    CHECK(a[i].y == b[i].y);
    CHECK(a[i].heading == b[i].heading);
    CHECK(a[i].confidence == b[i].confidence);
  }
}

}  // namespace

TEST_CASE("decode_all: any thread count, and concurrent calls, give one result", "[hardening][threads]") {
  // OpenCV's own worker pool is not instrumented, so TSan cannot see its
  // synchronisation and would blame OpenCV's internals; with it off, every
  // thread in this test is one of decode_all's.
  cv::setNumThreads(0);
  const Setup s = make_setup();
  const MosaicSource src(s.frame.mosaic.data(), s.frame.width, s.frame.height, size_t(s.frame.width));
  DecoderConfig cfg;
  cfg.num_colors = 2;
  const std::vector<DecodedPose> one = decode_all(src, cfg, s.clusters, 1).poses;
  CHECK(one.size() >= s.scene.robots.size() - 2);
  CHECK(one.size() <= s.scene.robots.size());

  for (int threads : {0, 2, 3, 8, 64}) {
    INFO(threads << " threads");
    check_same(one, decode_all(src, cfg, s.clusters, threads).poses);
  }

  // Four decodes of the same mosaic at once, each with its own pool: the
  // live tool's and a multi-tracker process's pattern.
  std::vector<std::vector<DecodedPose>> got(4);
  std::vector<std::thread> callers;
  for (int i = 0; i < 4; ++i)
    callers.emplace_back([&, i] { got[i] = decode_all(src, cfg, s.clusters, 1 + i).poses; });
  for (auto& t : callers) t.join();
  for (const auto& g : got) check_same(one, g);

  // No clusters, and more threads than clusters.
  CHECK(decode_all(src, cfg, {}, 8).poses.empty());
  check_same(decode_all(src, cfg, {s.clusters[0]}, 1).poses, decode_all(src, cfg, {s.clusters[0]}, 16).poses);
}

TEST_CASE("a worker pool kept across frames gives the one-thread result every time", "[hardening][threads]") {
  const Setup s = make_setup();
  const MosaicSource src(s.frame.mosaic.data(), s.frame.width, s.frame.height, s.frame.width);
  DecoderConfig cfg;
  cfg.radius_px = 13.0f;
  cfg.num_colors = 2;
  const std::vector<DecodedPose> one = decode_all(src, cfg, s.clusters, 1).poses;
  // One pool, many frames, as a tracker uses it; frames with no cluster and
  // with one in between.
  WorkerPool pool(3);
  CHECK(pool.threads() == 3);
  for (int frame = 0; frame < 20; ++frame) {
    INFO("frame " << frame);
    check_same(one, decode_all(src, cfg, s.clusters, pool).poses);
    CHECK(decode_all(src, cfg, {}, pool).poses.empty());
    check_same(decode_all(src, cfg, {s.clusters[0]}, 1).poses, decode_all(src, cfg, {s.clusters[0]}, pool).poses);
  }
}

TEST_CASE("a worker pool runs every task once and survives a throwing one", "[hardening][threads]") {
  WorkerPool pool(4);
  std::vector<std::atomic<int>> hits(1000);
  pool.run(hits.size(), [&](size_t i) { hits[i].fetch_add(1); });
  for (auto& h : hits) CHECK(h.load() == 1);
  // An exception reaches the caller after all workers stopped; the pool
  // keeps working afterwards.
  CHECK_THROWS_AS(pool.run(100, [](size_t i) {
    if (i == 37) throw std::runtime_error("task 37");
  }),
                  std::runtime_error);
  std::atomic<size_t> sum{0};
  pool.run(100, [&](size_t i) { sum.fetch_add(i); });
  CHECK(sum.load() == 4950);
  pool.run(0, [](size_t) { FAIL("no task for n = 0"); });
  // Two callers share one pool: their runs take turns.
  std::atomic<int> total{0};
  std::thread other([&] {
    for (int k = 0; k < 50; ++k) pool.run(10, [&](size_t) { total.fetch_add(1); });
  });
  for (int k = 0; k < 50; ++k) pool.run(10, [&](size_t) { total.fetch_add(1); });
  other.join();
  CHECK(total.load() == 1000);
}
