// Separate trackers used from separate threads at once give the same poses
// as one at a time (mrt.h: "Separate trackers ... may be used from separate
// threads at once"), on one shared context and on one context each.
#include <thread>

#include "api/api_fixture.hpp"
#include "hardening_util.hpp"

using namespace mrt_test;

namespace {

constexpr int kThreads = 4;
constexpr int kFrames = 3;

struct Work {
  std::vector<std::vector<uint8_t>> frames;
  mrt_params params;
};

// Per thread its own frame size and frames, so a mix-up of buffers between
// trackers would show as wrong poses, not as identical ones.
std::vector<Work> make_work() {
  std::vector<Work> w(kThreads);
  for (int i = 0; i < kThreads; ++i) {
    const int size = 256 + 128 * i;
    mrt_params_default(&w[i].params);
    w[i].params.width = w[i].params.height = size;
    w[i].params.decode_threads = 1 + i % 2;
    for (int f = 0; f < kFrames; ++f)
      w[i].frames.push_back(hardening::render_robots(size, size, 4 + 2 * i, uint64_t(100 * i + f)).mosaic);
  }
  return w;
}

using Poses = std::vector<std::vector<mrt_pose>>;  // per frame

void run_one(mrt_context* ctx, const Work& w, Poses& out, std::string& error) {
  mrt_tracker* t = nullptr;
  if (mrt_tracker_create(ctx, &w.params, &t) != MRT_SUCCESS) {
    error = mrt_last_error();
    return;
  }
  for (const auto& frame : w.frames) {
    std::vector<mrt_pose> poses(64);
    size_t n = 0;
    if (mrt_track_frame(t, frame.data(), frame.size(), poses.data(), poses.size(), &n, nullptr) != MRT_SUCCESS) {
      error = mrt_last_error();
      break;
    }
    poses.resize(n);
    out.push_back(poses);
  }
  mrt_tracker_destroy(t);
}

void check_same(const Poses& a, const Poses& b) {
  REQUIRE(a.size() == b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    REQUIRE(a[f].size() == b[f].size());
    for (size_t i = 0; i < a[f].size(); ++i) {
      // Bit for bit: the same inputs through the same code on one device.
      CHECK(a[f][i].id == b[f][i].id);
      CHECK(a[f][i].x == b[f][i].x);
      CHECK(a[f][i].y == b[f][i].y);
      CHECK(a[f][i].heading == b[f][i].heading);
      CHECK(a[f][i].confidence == b[f][i].confidence);
    }
  }
}

void run_parallel(const std::vector<Work>& work, const std::vector<mrt_context*>& ctx, std::vector<Poses>& got,
                  std::vector<std::string>& errors) {
  std::vector<std::thread> pool;
  for (int i = 0; i < kThreads; ++i)
    pool.emplace_back([&, i] { run_one(ctx[i], work[i], got[i], errors[i]); });
  for (auto& t : pool) t.join();
}

}  // namespace

TEST_CASE("trackers on separate threads match one at a time", "[hardening][threads]") {
  const std::vector<Work> work = make_work();
  std::vector<Poses> serial(kThreads);
  for (int i = 0; i < kThreads; ++i) {
    std::string e;
    run_one(shared_context(), work[i], serial[i], e);
    INFO(e);
    REQUIRE(e.empty());
    REQUIRE(serial[i].size() == size_t(kFrames));
    for (const auto& p : serial[i]) CHECK(p.size() == size_t(4 + 2 * i));
  }

  SECTION("one shared context") {
    std::vector<Poses> got(kThreads);
    std::vector<std::string> errors(kThreads);
    run_parallel(work, std::vector<mrt_context*>(kThreads, shared_context()), got, errors);
    for (int i = 0; i < kThreads; ++i) {
      INFO("thread " << i << ": " << errors[i]);
      CHECK(errors[i].empty());
      check_same(serial[i], got[i]);
    }
  }
  SECTION("one context per thread") {
    std::vector<mrt_context*> ctx(kThreads, nullptr);
    for (auto& c : ctx) REQUIRE(mrt_context_create(std::getenv("MRT_TEST_DEVICE") ? std::getenv("MRT_TEST_DEVICE") : "pocl", &c) == MRT_SUCCESS);
    std::vector<Poses> got(kThreads);
    std::vector<std::string> errors(kThreads);
    run_parallel(work, ctx, got, errors);
    for (auto* c : ctx) mrt_context_destroy(c);
    for (int i = 0; i < kThreads; ++i) {
      INFO("thread " << i << ": " << errors[i]);
      CHECK(errors[i].empty());
      check_same(serial[i], got[i]);
    }
  }
}
