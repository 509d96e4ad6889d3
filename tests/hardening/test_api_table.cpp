// Bad input to the C API, one table row per case, beyond what
// tests/api/test_api_errors.cpp already checks: every failure gives its
// status and a message naming the call, and leaves the outputs safe to use.
#include <climits>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "api/api_fixture.hpp"
#include "hardening_util.hpp"

using namespace mrt_test;

namespace {

mrt_params base_params() {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 256;
  p.height = 128;
  return p;
}

struct ParamRow {
  const char* name;
  std::function<void(mrt_params&)> tweak;
  mrt_status expect;
  const char* message_part;  // the message must name the field at fault
};

}  // namespace

TEST_CASE("tracker parameters: one row per bad value", "[hardening][api]") {
  const float inf = std::numeric_limits<float>::infinity();
  const ParamRow rows[] = {
      {"width INT_MAX", [](mrt_params& q) { q.width = INT_MAX - 1; }, MRT_INVALID_DIMENSIONS, "width"},
      {"width just over the limit", [](mrt_params& q) { q.width = 16386; }, MRT_INVALID_DIMENSIONS, "16384"},
      {"height INT_MIN", [](mrt_params& q) { q.height = INT_MIN; }, MRT_INVALID_DIMENSIONS, "height"},
      {"both zero", [](mrt_params& q) { q.width = q.height = 0; }, MRT_INVALID_DIMENSIONS, "width"},
      {"negative stride", [](mrt_params& q) { q.stride = -256; }, MRT_INVALID_DIMENSIONS, "stride"},
      {"stride width-1", [](mrt_params& q) { q.stride = 255; }, MRT_INVALID_DIMENSIONS, "stride"},
      {"bayer INT_MAX", [](mrt_params& q) { q.bayer = static_cast<mrt_bayer>(INT_MAX); },
       MRT_INVALID_BAYER_PATTERN, "bayer"},
      {"radius +inf", [inf](mrt_params& q) { q.radius_px = inf; }, MRT_INVALID_PARAMETER, "radius_px"},
      {"radius -inf", [inf](mrt_params& q) { q.radius_px = -inf; }, MRT_INVALID_PARAMETER, "radius_px"},
      {"radius negative", [](mrt_params& q) { q.radius_px = -13; }, MRT_INVALID_PARAMETER, "radius_px"},
      {"radius 200.5", [](mrt_params& q) { q.radius_px = 200.5f; }, MRT_INVALID_PARAMETER, "radius_px"},
      {"downscale -1", [](mrt_params& q) { q.downscale = -1; }, MRT_INVALID_PARAMETER, "downscale"},
      {"num_colors 0", [](mrt_params& q) { q.num_colors = 0; }, MRT_INVALID_PARAMETER, "num_colors"},
      {"num_colors -1", [](mrt_params& q) { q.num_colors = -1; }, MRT_INVALID_PARAMETER, "num_colors"},
      {"blue hue 180 when used", [](mrt_params& q) { q.num_colors = 2, q.colors[1].h_low = 180; },
       MRT_INVALID_PARAMETER, "colors[1]"},
      {"v low > high", [](mrt_params& q) { q.colors[0].v_low = 255, q.colors[0].v_high = 0; },
       MRT_INVALID_PARAMETER, "colors[0]"},
      {"detector -1", [](mrt_params& q) { q.detector = static_cast<mrt_detector>(-1); },
       MRT_INVALID_PARAMETER, "detector"},
      {"votes 0", [](mrt_params& q) { q.votes = 0; }, MRT_INVALID_PARAMETER, "votes"},
      {"votes -16", [](mrt_params& q) { q.votes = -16; }, MRT_INVALID_PARAMETER, "votes"},
      {"vote_threshold -1", [](mrt_params& q) { q.vote_threshold = -1; }, MRT_INVALID_PARAMETER,
       "vote_threshold"},
      {"sobel 256", [](mrt_params& q) { q.sobel_threshold = 256; }, MRT_INVALID_PARAMETER, "sobel_threshold"},
      {"sobel_exact -1", [](mrt_params& q) { q.sobel_exact = -1; }, MRT_INVALID_PARAMETER, "sobel_exact"},
      {"cluster +inf", [inf](mrt_params& q) { q.cluster_distance = inf; }, MRT_INVALID_PARAMETER,
       "cluster_distance"},
      {"cluster over 4 R", [](mrt_params& q) { q.cluster_distance = 52.5f; }, MRT_INVALID_PARAMETER,
       "cluster_distance"},
      {"max_robots 65537", [](mrt_params& q) { q.max_robots = 65537; }, MRT_INVALID_PARAMETER, "max_robots"},
      {"max_robots negative", [](mrt_params& q) { q.max_robots = -5; }, MRT_INVALID_PARAMETER, "max_robots"},
      {"max_candidates 1023", [](mrt_params& q) { q.max_candidates = 1023; }, MRT_INVALID_PARAMETER,
       "max_candidates"},
      {"max_candidates 2^24+1", [](mrt_params& q) { q.max_candidates = (1 << 24) + 1; },
       MRT_INVALID_PARAMETER, "max_candidates"},
      {"max_candidates INT_MIN", [](mrt_params& q) { q.max_candidates = INT_MIN; }, MRT_INVALID_PARAMETER,
       "max_candidates"},
      {"decode_threads 257", [](mrt_params& q) { q.decode_threads = 257; }, MRT_INVALID_PARAMETER,
       "decode_threads"},
  };
  for (const ParamRow& row : rows) {
    mrt_params q = base_params();
    row.tweak(q);
    INFO("row: " << row.name);
    mrt_tracker* t = reinterpret_cast<mrt_tracker*>(0x1);
    const mrt_status s = mrt_tracker_create(shared_context(), &q, &t);
    CHECK(s == row.expect);
    CHECK(t == nullptr);
    const std::string msg = mrt_last_error();
    INFO("message: " << msg);
    CHECK(msg.find("mrt_tracker_create") != std::string::npos);
    CHECK(msg.find(row.message_part) != std::string::npos);
    if (s == MRT_SUCCESS) mrt_tracker_destroy(t);
  }
}

TEST_CASE("edge values that are valid are accepted and track", "[hardening][api]") {
  // The smallest and oddest frames the checks let through must not crash the
  // pipeline: a 2 x 2 frame is far smaller than one ring.
  const struct {
    const char* name;
    int width, height, stride;
    float radius;
    int downscale;
  } rows[] = {
      {"2 x 2", 2, 2, 0, 13.0f, 1},
      {"2 x 2 full resolution", 2, 2, 0, 13.0f, 0},
      {"4 x 4096", 4, 4096, 0, 13.0f, 1},
      {"4096 x 4", 4096, 4, 0, 13.0f, 1},
      {"wide stride", 64, 64, 1 << 20, 13.0f, 1},
      {"radius 200 on a small frame", 64, 64, 0, 200.0f, 1},
      {"radius 4 full resolution", 64, 64, 0, 4.0f, 0},
  };
  for (const auto& row : rows) {
    INFO("row: " << row.name);
    mrt_params p = base_params();
    p.width = row.width;
    p.height = row.height;
    p.stride = row.stride;
    p.radius_px = row.radius;
    p.downscale = row.downscale;
    Tracker t = make_tracker(p);
    const size_t stride = row.stride ? size_t(row.stride) : size_t(row.width);
    // Exactly the documented minimum: stride * (height - 1) + width bytes.
    std::vector<uint8_t> frame(stride * size_t(row.height - 1) + size_t(row.width), 200);
    size_t n = 99;
    mrt_frame_info info{};
    const mrt_status s = mrt_track_frame(t.get(), frame.data(), frame.size(), nullptr, 0, &n, &info);
    INFO(mrt_last_error());
    CHECK(s == MRT_SUCCESS);
    CHECK(n == 0);
    CHECK(info.robots == 0);
  }
}

TEST_CASE("tracking calls: sizes and capacities", "[hardening][api]") {
  mrt_params p = base_params();
  p.width = 256;
  p.height = 256;
  Tracker t = make_tracker(p);
  const mrt::render::RenderedFrame img = hardening::render_robots(256, 256, 4, 7);
  REQUIRE(img.mosaic.size() == 256u * 256u);
  const std::vector<mrt_pose> all = track(t.get(), img.mosaic);
  REQUIRE(all.size() == 4);

  SECTION("size 0 and size one short") {
    for (size_t size : {size_t(0), img.mosaic.size() - 1}) {
      size_t n = 77;
      CHECK(mrt_track_frame(t.get(), img.mosaic.data(), size, nullptr, 0, &n, nullptr) ==
            MRT_INVALID_BUFFER_SIZE);
      CHECK(n == 0);
      CHECK(std::string(mrt_last_error()).find("needs 65536") != std::string::npos);
    }
  }
  SECTION("capacity too small: the most confident robots, the true count, info filled") {
    for (size_t cap : {size_t(0), size_t(1), size_t(3)}) {
      INFO("capacity " << cap);
      mrt_pose sentinel{};
      sentinel.id = -12345;
      std::vector<mrt_pose> poses(8, sentinel);
      size_t n = 0;
      mrt_frame_info info{};
      CHECK(mrt_track_frame(t.get(), img.mosaic.data(), img.mosaic.size(), cap ? poses.data() : nullptr,
                            cap, &n, &info) == MRT_CAPACITY_TOO_SMALL);
      CHECK(n == 4);
      CHECK(info.robots == 4);
      CHECK(std::string(mrt_last_error()).find("holds " + std::to_string(cap)) != std::string::npos);
      for (size_t i = 0; i < cap; ++i) CHECK(poses[i].id >= 0);
      // Nothing written past the capacity the caller gave.
      for (size_t i = cap; i < poses.size(); ++i) CHECK(poses[i].id == -12345);
    }
  }
  SECTION("capacity exactly the count succeeds and the last error is cleared") {
    std::vector<mrt_pose> poses(4);
    size_t n = 0;
    CHECK(mrt_track_frame(t.get(), img.mosaic.data(), img.mosaic.size(), poses.data(), 4, &n, nullptr) ==
          MRT_SUCCESS);
    CHECK(n == 4);
    CHECK(std::string(mrt_last_error()).empty());
  }
  SECTION("tiles: zero stride, zero size") {
    const uint8_t* tiles[4] = {img.mosaic.data(), img.mosaic.data(), img.mosaic.data(), img.mosaic.data()};
    size_t n = 5;
    CHECK(mrt_track_tiles(t.get(), tiles, 0, 128 * 128, nullptr, 0, &n, nullptr) == MRT_INVALID_DIMENSIONS);
    CHECK(n == 0);
    CHECK(mrt_track_tiles(t.get(), tiles, 128, 0, nullptr, 0, &n, nullptr) == MRT_INVALID_BUFFER_SIZE);
    CHECK(mrt_track_tiles(t.get(), tiles, 128, 128 * 128, nullptr, 8, &n, nullptr) == MRT_INVALID_VALUE);
  }
  SECTION("a failed call keeps the previous timings") {
    mrt_timings before{}, after{};
    REQUIRE(mrt_tracker_timings(t.get(), &before) == MRT_SUCCESS);
    size_t n = 0;
    CHECK(mrt_track_frame(t.get(), img.mosaic.data(), 1, nullptr, 0, &n, nullptr) == MRT_INVALID_BUFFER_SIZE);
    REQUIRE(mrt_tracker_timings(t.get(), &after) == MRT_SUCCESS);
    CHECK(after.total_ms == before.total_ms);
  }
}

TEST_CASE("pure calls on hostile values", "[hardening][api]") {
  const mrt_status all[] = {MRT_SUCCESS, MRT_DEVICE_NOT_FOUND, MRT_DEVICE_NOT_AVAILABLE,
                            MRT_OUT_OF_RESOURCES, MRT_OUT_OF_HOST_MEMORY, MRT_BUILD_PROGRAM_FAILURE,
                            MRT_INVALID_VALUE, MRT_INVALID_BINARY, MRT_INVALID_BUFFER_SIZE,
                            MRT_OPENCL_ERROR, MRT_INVALID_DIMENSIONS, MRT_INVALID_BAYER_PATTERN,
                            MRT_INVALID_PARAMETER, MRT_CAPACITY_TOO_SMALL, MRT_IO_ERROR,
                            MRT_INTERNAL_ERROR, MRT_PIPELINE_EMPTY, MRT_PIPELINE_FULL, MRT_FRAMES_IN_FLIGHT};
  for (mrt_status s : all) {
    const std::string text = mrt_status_string(s);
    INFO(text);
    CHECK(text.rfind("MRT_", 0) == 0);
    CHECK(text.size() > 12);
  }
  // -2010: just past the last status (MRT_FRAMES_IN_FLIGHT, 1.1).
  for (int v : {INT_MIN, -2010, -3, 1, INT_MAX})
    CHECK(std::string(mrt_status_string(static_cast<mrt_status>(v))) == "unknown mrt_status");
  const struct {
    const char* text;
    mrt_status expect;
  } bayer_rows[] = {{"", MRT_INVALID_BAYER_PATTERN},      {"GRB", MRT_INVALID_BAYER_PATTERN},
                    {" GRBG", MRT_INVALID_BAYER_PATTERN}, {"GRBG ", MRT_INVALID_BAYER_PATTERN},
                    {"gRbG", MRT_SUCCESS},                {"\xff\xfe\xfd\xfc", MRT_INVALID_BAYER_PATTERN}};
  for (const auto& row : bayer_rows) {
    INFO("bayer text '" << row.text << "'");
    mrt_bayer b = MRT_BAYER_BGGR;
    CHECK(mrt_bayer_parse(row.text, &b) == row.expect);
    // A refused name leaves the output as it was.
    if (row.expect != MRT_SUCCESS) CHECK(b == MRT_BAYER_BGGR);
  }
  CHECK(mrt_bayer_name(static_cast<mrt_bayer>(-1)) == nullptr);
  mrt_params_default(nullptr);
  CHECK(mrt_context_create("", nullptr) == MRT_INVALID_VALUE);
}
