// Bad input to every API call: the right status, a message, no crash, no leak
// (the suite also runs under AddressSanitizer/LeakSanitizer).
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <vector>

#include "api_fixture.hpp"

using namespace mrt_test;

namespace {
mrt_params good_params() {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 256;
  p.height = 128;
  return p;
}

mrt_status create_with(const mrt_params &p) {
  mrt_tracker *t = reinterpret_cast<mrt_tracker *>(0x1);
  mrt_status s = mrt_tracker_create(shared_context(), &p, &t);
  if (s == MRT_SUCCESS) mrt_tracker_destroy(t);
  else CHECK(t == nullptr);
  if (s != MRT_SUCCESS) CHECK(std::strlen(mrt_last_error()) > 0);
  return s;
}
}  // namespace

TEST_CASE("status strings and version") {
  CHECK(std::string(mrt_status_string(MRT_SUCCESS)).find("MRT_SUCCESS") == 0);
  CHECK(std::string(mrt_status_string(MRT_CAPACITY_TOO_SMALL)).find("MRT_CAPACITY_TOO_SMALL") == 0);
  CHECK(std::string(mrt_status_string(static_cast<mrt_status>(12345))) == "unknown mrt_status");
  // Codes that mean the same as OpenCL's have OpenCL's value.
  CHECK(MRT_INVALID_VALUE == -30);
  CHECK(MRT_DEVICE_NOT_FOUND == -1);
  int a = -1, b = -1, c = -1;
  mrt_version(&a, &b, &c);
  CHECK(a == MRT_VERSION_MAJOR);
  CHECK(b == MRT_VERSION_MINOR);
  CHECK(c == MRT_VERSION_PATCH);
  mrt_version(nullptr, nullptr, nullptr);
  CHECK(std::string(mrt_version_string()) == MRT_VERSION_STRING);
}

TEST_CASE("bayer names") {
  mrt_bayer b = MRT_BAYER_GRBG;
  CHECK(mrt_bayer_parse("rggb", &b) == MRT_SUCCESS);
  CHECK(b == MRT_BAYER_RGGB);
  CHECK(mrt_bayer_parse("GBRG", &b) == MRT_SUCCESS);
  CHECK(b == MRT_BAYER_GBRG);
  CHECK(mrt_bayer_parse("RGB", &b) == MRT_INVALID_BAYER_PATTERN);
  CHECK(mrt_bayer_parse("GRBGX", &b) == MRT_INVALID_BAYER_PATTERN);
  CHECK(mrt_bayer_parse(nullptr, &b) == MRT_INVALID_VALUE);
  CHECK(mrt_bayer_parse("GRBG", nullptr) == MRT_INVALID_VALUE);
  CHECK(std::string(mrt_bayer_name(MRT_BAYER_BGGR)) == "BGGR");
  CHECK(mrt_bayer_name(static_cast<mrt_bayer>(7)) == nullptr);
}

TEST_CASE("context creation errors") {
  CHECK(mrt_context_create("pocl", nullptr) == MRT_INVALID_VALUE);
  mrt_context *c = reinterpret_cast<mrt_context *>(0x1);
  CHECK(mrt_context_create("no-such-device-anywhere", &c) == MRT_DEVICE_NOT_FOUND);
  CHECK(c == nullptr);
  // The message lists what was found, so a user can pick.
  CHECK(std::string(mrt_last_error()).find("found:") != std::string::npos);
  CHECK(mrt_context_create("9:9", &c) == MRT_DEVICE_NOT_FOUND);
  mrt_context_destroy(nullptr);
  CHECK(std::string(mrt_context_device_name(nullptr)).empty());
  CHECK(std::string(mrt_context_device_name(shared_context())).size() > 3);
}

TEST_CASE("tracker creation rejects bad parameters") {
  mrt_params p = good_params();
  REQUIRE(create_with(p) == MRT_SUCCESS);
  mrt_tracker *t = nullptr;
  CHECK(mrt_tracker_create(nullptr, &p, &t) == MRT_INVALID_VALUE);
  CHECK(mrt_tracker_create(shared_context(), nullptr, &t) == MRT_INVALID_VALUE);
  CHECK(mrt_tracker_create(shared_context(), &p, nullptr) == MRT_INVALID_VALUE);

  struct Case {
    const char *name;
    void (*tweak)(mrt_params &);
    mrt_status expect;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  static float s_nan;
  s_nan = nan;
  const Case cases[] = {
      {"zero width", [](mrt_params &q) { q.width = 0; }, MRT_INVALID_DIMENSIONS},
      {"negative height", [](mrt_params &q) { q.height = -8; }, MRT_INVALID_DIMENSIONS},
      {"odd width", [](mrt_params &q) { q.width = 255; }, MRT_INVALID_DIMENSIONS},
      {"odd height", [](mrt_params &q) { q.height = 127; }, MRT_INVALID_DIMENSIONS},
      {"huge", [](mrt_params &q) { q.width = 1 << 20; }, MRT_INVALID_DIMENSIONS},
      {"stride < width", [](mrt_params &q) { q.stride = 100; }, MRT_INVALID_DIMENSIONS},
      {"unknown bayer", [](mrt_params &q) { q.bayer = static_cast<mrt_bayer>(9); }, MRT_INVALID_BAYER_PATTERN},
      {"negative bayer", [](mrt_params &q) { q.bayer = static_cast<mrt_bayer>(-1); }, MRT_INVALID_BAYER_PATTERN},
      {"radius NaN", [](mrt_params &q) { q.radius_px = s_nan; }, MRT_INVALID_PARAMETER},
      {"radius tiny", [](mrt_params &q) { q.radius_px = 1.0f; }, MRT_INVALID_PARAMETER},
      {"radius too small to downscale", [](mrt_params &q) { q.radius_px = 6.0f; }, MRT_INVALID_PARAMETER},
      {"three colours", [](mrt_params &q) { q.num_colors = 3; }, MRT_INVALID_PARAMETER},
      {"hue 200", [](mrt_params &q) { q.colors[0].h_high = 200; }, MRT_INVALID_PARAMETER},
      {"s low > high", [](mrt_params &q) { q.colors[0].s_low = 200, q.colors[0].s_high = 100; },
       MRT_INVALID_PARAMETER},
      {"detector 5", [](mrt_params &q) { q.detector = static_cast<mrt_detector>(5); }, MRT_INVALID_PARAMETER},
      {"votes 20", [](mrt_params &q) { q.votes = 20; }, MRT_INVALID_PARAMETER},
      {"threshold > votes", [](mrt_params &q) { q.vote_threshold = 17; }, MRT_INVALID_PARAMETER},
      {"sobel 0", [](mrt_params &q) { q.sobel_threshold = 0; }, MRT_INVALID_PARAMETER},
      {"sobel_exact 2", [](mrt_params &q) { q.sobel_exact = 2; }, MRT_INVALID_PARAMETER},
      {"downscale 3", [](mrt_params &q) { q.downscale = 3; }, MRT_INVALID_PARAMETER},
      {"cluster NaN", [](mrt_params &q) { q.cluster_distance = s_nan; }, MRT_INVALID_PARAMETER},
      {"cluster negative", [](mrt_params &q) { q.cluster_distance = -1; }, MRT_INVALID_PARAMETER},
      {"max_robots 0", [](mrt_params &q) { q.max_robots = 0; }, MRT_INVALID_PARAMETER},
      {"max_candidates 10", [](mrt_params &q) { q.max_candidates = 10; }, MRT_INVALID_PARAMETER},
      {"decode_threads -1", [](mrt_params &q) { q.decode_threads = -1; }, MRT_INVALID_PARAMETER},
      {"unique_ids 2", [](mrt_params &q) { q.unique_ids = 2; }, MRT_INVALID_PARAMETER},
      {"white_balance 2", [](mrt_params &q) { q.white_balance = 2; }, MRT_INVALID_PARAMETER},
      {"white_balance_cols 0", [](mrt_params &q) { q.white_balance_cols = 0; }, MRT_INVALID_PARAMETER},
      {"white_balance_rows 17", [](mrt_params &q) { q.white_balance_rows = 17; }, MRT_INVALID_PARAMETER},
  };
  for (const Case &c : cases) {
    mrt_params q = good_params();
    c.tweak(q);
    INFO(c.name);
    CHECK(create_with(q) == c.expect);
  }
}

TEST_CASE("tracking calls reject bad arguments") {
  mrt_params p = good_params();
  Tracker t = make_tracker(p);
  std::vector<uint8_t> frame(size_t(p.width) * p.height, 80);
  std::vector<mrt_pose> poses(8);
  size_t n = 99;
  CHECK(mrt_track_frame(nullptr, frame.data(), frame.size(), poses.data(), 8, &n, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_track_frame(t.get(), nullptr, frame.size(), poses.data(), 8, &n, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_track_frame(t.get(), frame.data(), frame.size(), nullptr, 8, &n, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_track_frame(t.get(), frame.data(), frame.size(), poses.data(), 8, nullptr, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_track_frame(t.get(), frame.data(), frame.size() - 1, poses.data(), 8, &n, nullptr) ==
        MRT_INVALID_BUFFER_SIZE);
  CHECK(n == 0);
  mrt_timings tm;
  CHECK(mrt_tracker_timings(t.get(), &tm) == MRT_INVALID_VALUE);  // nothing tracked yet
  // A grey frame has no robots; capacity 0 with NULL poses is fine.
  CHECK(mrt_track_frame(t.get(), frame.data(), frame.size(), nullptr, 0, &n, nullptr) == MRT_SUCCESS);
  CHECK(n == 0);
  CHECK(mrt_tracker_timings(t.get(), &tm) == MRT_SUCCESS);
  CHECK(tm.total_ms > 0);
  CHECK(mrt_tracker_timings(t.get(), nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_tracker_timings(nullptr, &tm) == MRT_INVALID_VALUE);

  const uint8_t *tiles[4] = {frame.data(), frame.data(), frame.data(), nullptr};
  const size_t tile_bytes = size_t(p.width / 2) * (p.height / 2);
  CHECK(mrt_track_tiles(t.get(), tiles, p.width / 2, tile_bytes, poses.data(), 8, &n, nullptr) ==
        MRT_INVALID_VALUE);
  tiles[3] = frame.data();
  CHECK(mrt_track_tiles(t.get(), nullptr, p.width / 2, tile_bytes, poses.data(), 8, &n, nullptr) ==
        MRT_INVALID_VALUE);
  CHECK(mrt_track_tiles(t.get(), tiles, p.width / 2 - 1, tile_bytes, poses.data(), 8, &n, nullptr) ==
        MRT_INVALID_DIMENSIONS);
  CHECK(mrt_track_tiles(t.get(), tiles, p.width / 2, tile_bytes - 1, poses.data(), 8, &n, nullptr) ==
        MRT_INVALID_BUFFER_SIZE);
  CHECK(mrt_track_tiles(t.get(), tiles, p.width / 2, tile_bytes, poses.data(), 8, &n, nullptr) == MRT_SUCCESS);
  mrt_tracker_destroy(nullptr);
}

TEST_CASE("odd tiles are refused") {
  mrt_params p = good_params();
  p.width = 254;  // tiles 127 wide: odd
  p.height = 128;
  Tracker t = make_tracker(p);
  std::vector<uint8_t> tile(127 * 64, 80);
  const uint8_t *tiles[4] = {tile.data(), tile.data(), tile.data(), tile.data()};
  size_t n = 0;
  CHECK(mrt_track_tiles(t.get(), tiles, 127, tile.size(), nullptr, 0, &n, nullptr) == MRT_INVALID_DIMENSIONS);
}

TEST_CASE("white balance parameters: defaults, the grid's range, errors naming the field") {
  mrt_params d;
  mrt_params_default(&d);
  CHECK(d.white_balance == 1);
  CHECK(d.white_balance_cols == 2);
  CHECK(d.white_balance_rows == 2);
  struct Case {
    void (*tweak)(mrt_params &);
    const char *field;
  };
  const Case cases[] = {
      {[](mrt_params &q) { q.white_balance = -1; }, "white_balance must be 0 or 1 (got -1)"},
      {[](mrt_params &q) { q.white_balance_cols = 0; }, "white_balance_cols must be 1..16 (got 0)"},
      {[](mrt_params &q) { q.white_balance_rows = 99; }, "white_balance_rows must be 1..16 (got 99)"},
  };
  for (const Case &c : cases) {
    mrt_params q = good_params();
    c.tweak(q);
    CHECK(create_with(q) == MRT_INVALID_PARAMETER);
    CHECK_THAT(mrt_last_error(), Catch::Contains(c.field));
  }
  // Every grid of the range, and off, make a tracker.
  for (auto [cols, rows, on] : {std::tuple{1, 1, 1}, std::tuple{16, 16, 1}, std::tuple{3, 5, 1}, std::tuple{2, 2, 0}}) {
    mrt_params q = good_params();
    q.white_balance_cols = cols;
    q.white_balance_rows = rows;
    q.white_balance = on;
    INFO(cols << "x" << rows << " on " << on);
    CHECK(create_with(q) == MRT_SUCCESS);
  }
}
