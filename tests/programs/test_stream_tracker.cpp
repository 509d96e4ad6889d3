// A tracker on a streaming program binary (mrt-clc --stream: the FPGA form
// of the kernels emulated over buffers on PoCL) runs the streaming pipeline
// and gives the poses of the NDRange tracker, for 1, 2 and 4 streams, on the
// shared test data and on rendered frames with robots on the band seams; its
// candidate count and saturation flag are the NDRange form's; a binary built
// for other compile-time sizes than the tracker's parameters is refused
// with MRT_INVALID_BINARY and a message naming both values; a context built
// from source keeps the NDRange pipeline; mrt-replay --device BINARY tracks
// end to end.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "api/handles.hpp"
#include "api/params.hpp"
#include "cl/stream_defines.hpp"
#include "common/pgm_io.hpp"
#include "detect/detection_pipeline.hpp"
#include "detect/stream_detection_pipeline.hpp"
#include "marker_renderer.hpp"
#include "mrt/mrt.h"
#include "programs_fixture.hpp"
#include "replay_test_util.hpp"

using namespace mrt_test;

namespace {

Tracker make_tracker(mrt_context *ctx, const mrt_params &p) {
  mrt_tracker *t = nullptr;
  const mrt_status s = mrt_tracker_create(ctx, &p, &t);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  return Tracker(t, mrt_tracker_destroy);
}

// The source build's context, shared by the cases (it is the reference).
mrt_context *source_context() {
  static Context ctx = open_context("pocl");
  return ctx.get();
}

// mrt-clc --stream's binary for these sizes, built once per run.
std::string stream_binary(int width, int height, int streams, const std::string &more = "") {
  static std::map<std::string, std::string> built;
  const std::string key = std::to_string(width) + "x" + std::to_string(height) + "-s" + std::to_string(streams) + more;
  auto it = built.find(key);
  if (it != built.end()) return it->second;
  const std::string dir = fresh_dir("stream-" + key);
  const std::string bin = dir + "/mrt-stream.bin";
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(run_mrt_clc("--stream --width " + std::to_string(width) + " --height " + std::to_string(height) +
                      " --streams " + std::to_string(streams) + " " + more + " --device pocl -o '" + bin +
                      "' > /dev/null") == 0);
  WARN("mrt-clc --stream " << key << ": "
                           << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
  built[key] = bin;
  return bin;
}

struct Tracked {
  std::vector<mrt_pose> poses;
  mrt_frame_info info{};
};

Tracked track(mrt_tracker *t, const std::vector<uint8_t> &mosaic) {
  Tracked r;
  r.poses.resize(1024);
  size_t n = 0;
  const mrt_status s = mrt_track_frame(t, mosaic.data(), mosaic.size(), r.poses.data(), r.poses.size(), &n, &r.info);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  r.poses.resize(n);
  return r;
}

void require_same_poses(const Tracked &st, const Tracked &nd) {
  CHECK(st.info.candidates == nd.info.candidates);
  CHECK(st.info.flags == nd.info.flags);
  CHECK(st.info.clusters == nd.info.clusters);
  REQUIRE(st.poses.size() == nd.poses.size());
  for (size_t i = 0; i < st.poses.size(); ++i) {
    INFO("pose " << i << " id " << nd.poses[i].id << " at " << nd.poses[i].x << ", " << nd.poses[i].y);
    CHECK(st.poses[i].id == nd.poses[i].id);
    CHECK(st.poses[i].color == nd.poses[i].color);
    CHECK(st.poses[i].x == nd.poses[i].x);
    CHECK(st.poses[i].y == nd.poses[i].y);
    CHECK(st.poses[i].heading == nd.poses[i].heading);
    CHECK(st.poses[i].confidence == nd.poses[i].confidence);
  }
}

const mrt::detect::StreamDetectionPipeline *stream_pipeline(const mrt_tracker *t) {
  return dynamic_cast<const mrt::detect::StreamDetectionPipeline *>(t->pipeline.get());
}

std::vector<uint8_t> read_frame(const std::string &set, const std::string &name, int &w, int &h) {
  mrt::tools::GrayImage img;
  std::string err;
  const char *root = std::getenv("MRT_TESTDATA");
  REQUIRE(root);
  INFO(err);
  REQUIRE(mrt::tools::read_pgm(std::string(root) + "/" + set + "/" + name, img, err));
  w = img.width;
  h = img.height;
  return img.pixels;
}

// A rendered two-colour arena with, besides the random robots, one robot
// centred on each seam between the 4 streams' bands (H/4, H/2, 3H/4).
mrt::render::RenderedFrame render_with_seam_robots(int w, int h, uint64_t seed, mrt_bayer &bayer) {
  mrt::render::LayoutSpec l;
  l.width = w;
  l.height = h;
  l.robots = 18;
  l.blue_fraction = 0.4;
  l.seed = seed;
  mrt::render::SceneSpec scene = mrt::render::random_scene(l);
  scene.seed = seed;
  const double R = scene.radius_px;
  int next_id = 40;
  for (int k = 1; k <= 3; ++k) {
    const double y = double(k * h / 4);
    for (double x = 3 * R; x < w - 3 * R; x += R) {
      bool free = true;
      for (const auto &r : scene.robots) free &= std::hypot(r.x - x, r.y - y) > 3.2 * R;
      for (const auto &d : scene.distractors) free &= std::hypot(d.x - x, d.y - y) > 3.2 * R + d.a;
      if (!free) continue;
      mrt::render::RobotSpec r;
      r.id = next_id++;
      r.x = x + 0.37;
      r.y = y + 0.21;
      r.heading = 0.4 * k;
      r.color = k == 2 ? MRT_COLOR_BLUE : MRT_COLOR_RED;
      scene.robots.push_back(r);
      break;
    }
  }
  bayer = scene.bayer;
  return mrt::render::render_scene(scene);
}

}  // namespace

TEST_CASE("a tracker on a streaming binary gives the NDRange tracker's poses", "[stream][tracker]") {
  const int streams = GENERATE(1, 2, 4);
  INFO(streams << " streams");

  SECTION("small16, every frame") {
    int w = 0, h = 0;
    std::vector<std::vector<uint8_t>> frames;
    for (const char *name : {"000000.pgm", "000001.pgm", "000002.pgm", "000003.pgm"})
      frames.push_back(read_frame("small16", name, w, h));
    Context ctx = open_context(stream_binary(w, h, streams));
    mrt_params p;
    mrt_params_default(&p);
    p.width = w;
    p.height = h;
    Tracker st = make_tracker(ctx.get(), p);
    Tracker nd = make_tracker(source_context(), p);
    const auto *sp = stream_pipeline(st.get());
    REQUIRE(sp != nullptr);
    CHECK(sp->streams() == streams);
    CHECK(sp->form() == mrt::detect::StreamDetectionPipeline::Form::Emulated);
    CHECK(stream_pipeline(nd.get()) == nullptr);
    CHECK(dynamic_cast<const mrt::detect::DetectionPipeline *>(nd->pipeline.get()) != nullptr);
    for (size_t f = 0; f < frames.size(); ++f) {
      INFO("frame " << f);
      const Tracked a = track(st.get(), frames[f]), b = track(nd.get(), frames[f]);
      CHECK(b.poses.size() == 16);
      require_same_poses(a, b);
    }
    // Four camera tiles of frame 0: the whole frame's poses.
    {
      const int tw = w / 2, th = h / 2;
      std::vector<std::vector<uint8_t>> tiles(4, std::vector<uint8_t>(size_t(tw) * size_t(th)));
      for (int i = 0; i < 4; ++i)
        for (int y = 0; y < th; ++y)
          std::copy_n(frames[0].data() + size_t((i >> 1) * th + y) * size_t(w) + size_t((i & 1) * tw), tw,
                      tiles[size_t(i)].data() + size_t(y) * size_t(tw));
      const uint8_t *four[4] = {tiles[0].data(), tiles[1].data(), tiles[2].data(), tiles[3].data()};
      Tracked a;
      a.poses.resize(1024);
      size_t n = 0;
      const mrt_status s = mrt_track_tiles(st.get(), four, size_t(tw), tiles[0].size(), a.poses.data(),
                                           a.poses.size(), &n, &a.info);
      INFO(mrt_last_error());
      REQUIRE(s == MRT_SUCCESS);
      a.poses.resize(n);
      INFO("tiles of frame 0");
      require_same_poses(a, track(nd.get(), frames[0]));
    }
    mrt_timings tm{};
    REQUIRE(mrt_tracker_timings(st.get(), &tm) == MRT_SUCCESS);
    WARN(streams << " streams, small16 (emulated on PoCL): segment " << tm.segment_ms << " ms, sobel " << tm.sobel_ms
                 << " ms, csw " << tm.detect_ms << " ms, write " << tm.compact_ms << " ms, total " << tm.total_ms
                 << " ms");
  }

  SECTION("rendered, two colours, robots on the band seams, another height than the binary's") {
    mrt_bayer bayer = MRT_BAYER_GRBG;
    const mrt::render::RenderedFrame frame = render_with_seam_robots(1024, 768, 23, bayer);
    // The frame height is a run-time value of the streaming kernels: the
    // 1024 x 1024 binary tracks 1024 x 768 frames.
    Context ctx = open_context(stream_binary(1024, 1024, streams));
    mrt_params p = two_colour_params(frame, bayer);
    Tracker st = make_tracker(ctx.get(), p);
    Tracker nd = make_tracker(source_context(), p);
    const Tracked a = track(st.get(), frame.mosaic), b = track(nd.get(), frame.mosaic);
    CHECK(b.poses.size() >= 18);
    int blue = 0;
    for (const auto &pose : b.poses) blue += pose.color == MRT_COLOR_BLUE;
    CHECK(blue > 0);
    require_same_poses(a, b);
  }

  SECTION("a candidate list past max_candidates is flagged as the NDRange one is") {
    mrt_bayer bayer = MRT_BAYER_GRBG;
    const mrt::render::RenderedFrame frame = render_with_seam_robots(1024, 768, 29, bayer);
    Context ctx = open_context(stream_binary(1024, 1024, streams));
    mrt_params p = two_colour_params(frame, bayer);
    p.vote_threshold = 2;
    p.max_candidates = 1024;
    Tracker st = make_tracker(ctx.get(), p);
    Tracker nd = make_tracker(source_context(), p);
    const Tracked a = track(st.get(), frame.mosaic), b = track(nd.get(), frame.mosaic);
    REQUIRE(b.info.candidates > 1024);
    CHECK((b.info.flags & MRT_FLAG_CANDIDATES_SATURATED) != 0);
    CHECK(a.info.candidates == b.info.candidates);
    CHECK(a.info.flags == b.info.flags);
    // Below the capacity, the same poses again.
    p.max_candidates = int(b.info.candidates) + 1;
    Tracker st2 = make_tracker(ctx.get(), p);
    Tracker nd2 = make_tracker(source_context(), p);
    const Tracked c = track(st2.get(), frame.mosaic), d = track(nd2.get(), frame.mosaic);
    CHECK((d.info.flags & MRT_FLAG_CANDIDATES_SATURATED) == 0);
    require_same_poses(c, d);
  }
}

TEST_CASE("arena64 on a 4-stream 2048 x 2048 binary (configuration C)", "[stream][tracker]") {
  int w = 0, h = 0;
  const std::vector<uint8_t> frame = read_frame("arena64", "000000.pgm", w, h);
  Context ctx = open_context(stream_binary(w, h, 4));
  mrt_params p;
  mrt_params_default(&p);
  p.width = w;
  p.height = h;
  Tracker st = make_tracker(ctx.get(), p);
  Tracker nd = make_tracker(source_context(), p);
  const Tracked a = track(st.get(), frame), b = track(nd.get(), frame);
  CHECK(b.poses.size() == 64);
  require_same_poses(a, b);
}

namespace {

// mrt_tracker_create with p on ctx must fail with MRT_INVALID_BINARY and a
// message that holds every part of `says`.
void require_refused(mrt_context *ctx, const mrt_params &p, const std::vector<std::string> &says) {
  mrt_tracker *t = nullptr;
  const mrt_status s = mrt_tracker_create(ctx, &p, &t);
  const std::string msg = mrt_last_error();
  INFO(msg);
  CHECK(t == nullptr);
  REQUIRE(s == MRT_INVALID_BINARY);
  for (const std::string &part : says) CHECK(msg.find(part) != std::string::npos);
}

}  // namespace

TEST_CASE("a streaming binary of other compile-time sizes is refused, naming both values", "[stream][tracker]") {
  const std::string bin = stream_binary(1024, 1024, 2);
  Context ctx = open_context(bin);
  mrt_params p;
  mrt_params_default(&p);
  p.width = 1024;
  p.height = 1024;

  SECTION("width") {
    p.width = 512;
    require_refused(ctx.get(), p, {bin, "frame width 1024 (MRT_STREAM_WIDTH)", "the tracker's width is 512"});
  }
  SECTION("radius") {
    p.radius_px = 17;
    require_refused(ctx.get(), p,
                    {"built for radius_px 13 (MRT_STREAM_RADIUS=6)", "the tracker's radius_px is 17 (MRT_STREAM_RADIUS=8)"});
  }
  SECTION("a radius of the same reach but another circle") {
    p.radius_px = 12;
    require_refused(ctx.get(), p,
                    {"built for radius_px 13 (MRT_STREAM_OFFSETS=6,0,", "the tracker's radius_px is 12 (MRT_STREAM_OFFSETS="});
  }
  SECTION("a radius that makes the same circle is not a mismatch") {
    p.radius_px = 13.05f;
    mrt_tracker *t = nullptr;
    INFO(mrt_last_error());
    CHECK(mrt_tracker_create(ctx.get(), &p, &t) == MRT_SUCCESS);
    mrt_tracker_destroy(t);
  }
  SECTION("votes") {
    p.votes = 32;
    require_refused(ctx.get(), p, {"built for 16 votes (MRT_STREAM_VOTES)", "the tracker's votes is 32"});
  }
  SECTION("downscale") {
    p.downscale = 0;
    require_refused(ctx.get(), p, {"built for downscale 1 (MRT_STREAM_STEP=2)", "the tracker's downscale is 0"});
  }
  SECTION("a frame too low for the streams") {
    p.height = 2;
    require_refused(ctx.get(), p, {"height 2 is too low", "2 streams"});
  }
  SECTION("a binary of another width, built so") {
    Context other = open_context(stream_binary(512, 512, 1));
    require_refused(other.get(), p, {"frame width 512 (MRT_STREAM_WIDTH)", "the tracker's width is 1024"});
  }
  SECTION("a record that does not name the sizes") {
    const std::string dir = fresh_dir("stream-unsized");
    const std::string t = dir + "/unsized.bin";
    write_bytes(t, read_bytes(bin));
    std::string rec = read_text(bin + ".mrtmeta");
    const auto at = rec.find(" -DMRT_STREAM_WIDTH=");
    REQUIRE(at != std::string::npos);
    rec.erase(at, rec.find('\n', at) - at);
    write_text(t + ".mrtmeta", rec);
    Context unsized = open_context(t);
    require_refused(unsized.get(), p, {t, "do not name MRT_STREAM_WIDTH"});
  }
  SECTION("an emulated binary recorded as the channel form") {
    const std::string dir = fresh_dir("stream-as-aocx");
    const std::string t = dir + "/as.aocx";
    write_bytes(t, read_bytes(bin));
    REQUIRE(run_mrt_clc("--stream --width 1024 --height 1024 --streams 2 --record '" + t +
                        "' --device pocl > /dev/null") == 0);
    const std::string rec = read_text(t + ".mrtmeta");
    CHECK(rec.find("-DMRT_STREAM_WIDTH=1024") != std::string::npos);
    CHECK(rec.find("MRT_STREAM_EMULATE") == std::string::npos);
    Context as_aocx = open_context(t);
    require_refused(as_aocx.get(), p, {"emulated form", "no -DMRT_STREAM_EMULATE"});
  }
}

TEST_CASE("mrt-clc --stream wants -o or --record and valid sizes", "[stream][clc]") {
  const std::string dir = fresh_dir("stream-args");
  CHECK(run_mrt_clc("--stream --width 64 --height 64 --list 2> /dev/null") == 2);
  CHECK(run_mrt_clc("--stream --width 64 --height 64 2> /dev/null") == 2);
  CHECK(run_mrt_clc("--stream --width 63 --height 64 -o '" + dir + "/x.bin' 2> /dev/null") == 2);
  CHECK(run_mrt_clc("--stream --width 64 --height 64 --streams 3 -o '" + dir + "/x.bin' 2> /dev/null") == 2);
  CHECK(run_mrt_clc("--stream --width 64 --height 64 --votes 20 -o '" + dir + "/x.bin' 2> /dev/null") == 2);
  CHECK_FALSE(exists(dir + "/x.bin"));
}

TEST_CASE("mrt-replay --device STREAMING-BINARY tracks end to end", "[stream][replay]") {
  const char *root = std::getenv("MRT_TESTDATA");
  REQUIRE(root);
  const std::string small16 = std::string(root) + "/small16";
  const std::string bin = stream_binary(1024, 1024, 4);
  replay_test::TempDir d;
  const replay_test::RunResult st =
      replay_test::run_replay({"--device", bin, "--truth", small16, "--truth-json", d / "score.json", "--csv", small16});
  INFO("stderr: " << st.err);
  REQUIRE(st.exit_code == 0);
  CHECK_THAT(st.err, Catch::Contains("4 frames in") && Catch::Contains("precision 100.000 %") &&
                         Catch::Contains("recall 100.000 %") && Catch::Contains("ID accuracy 100.000 %"));
  const replay_test::RunResult nd = replay_test::run_replay({"--device", "pocl", "--csv", small16});
  REQUIRE(nd.exit_code == 0);
  CHECK(replay_test::lines_of(st.out).size() == 1 + 4 * 16);
  CHECK(st.out == nd.out);

  // Parameters the binary was not built for: one error line, exit 1.
  const replay_test::RunResult bad = replay_test::run_replay({"--device", bin, "--radius", "17", small16});
  INFO("stderr: " << bad.err);
  CHECK(bad.exit_code == 1);
  CHECK(bad.out.empty());
  CHECK(replay_test::lines_of(bad.err).size() == 1);
  CHECK_THAT(bad.err, Catch::Contains("MRT_INVALID_BINARY") && Catch::Contains("radius_px 13") &&
                          Catch::Contains("radius_px is 17"));
}

TEST_CASE("the streaming sizes are read back from build options", "[stream][options]") {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 640;
  p.height = 480;
  p.radius_px = 12.5f;
  const mrt::detect::DetectionConfig cfg = mrt::detection_config(p);
  const std::string defs = mrt::cl::emulated_stream_options(cfg, 4);
  const mrt::cl::StreamSizes s = mrt::cl::parse_stream_sizes("-cl-std=CL1.2 -DMRT_PIXEL_VEC=16 " + defs);
  CHECK(s.width == 640);
  CHECK(s.step == 2);
  CHECK(s.bands == 4);
  CHECK(s.votes == 16);
  CHECK(s.radius_px == "12.5");
  CHECK(s.emulated);
  CHECK(mrt::cl::stream_mismatch(s, cfg).empty());
  // "-D NAME=VALUE" as well as "-DNAME=VALUE"; no EMULATE: the channel form.
  std::string spaced = mrt::cl::stream_defines(cfg, 2);
  for (size_t at = spaced.find("-D"); at != std::string::npos; at = spaced.find("-D", at + 3)) spaced.insert(at + 2, " ");
  const mrt::cl::StreamSizes t = mrt::cl::parse_stream_sizes(spaced);
  CHECK(t.bands == 2);
  CHECK_FALSE(t.emulated);
  CHECK(t.offsets == s.offsets);
  CHECK_THROWS_WITH(mrt::cl::parse_stream_sizes("-cl-std=CL1.2"), Catch::Contains("MRT_STREAM_WIDTH"));
  CHECK_THROWS_WITH(mrt::cl::parse_stream_sizes("-DMRT_STREAM_WIDTH=64x -DMRT_STREAM_STEP=2"),
                    Catch::Contains("MRT_STREAM_WIDTH=64x"));
}
