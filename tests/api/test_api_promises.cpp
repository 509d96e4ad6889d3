// What mrt.h promises beyond bad input (issue 14): a context destroyed
// before its trackers, buffers larger than the frame, mrt_last_error and the
// timings as documented, the radius bound with downscale, warm-up, and
// device specs that are never mistaken for files.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "api_fixture.hpp"
#include "async_fixture.hpp"
#include "pgm_io.hpp"

using namespace mrt_test;

namespace {

struct Frame {
  mrt::tools::GrayImage img;
  mrt::tools::Truth truth;
};

// small16/000000: 16 robots, every one found with its ID (test_golden_shared).
const Frame &small16() {
  static Frame f = [] {
    Frame r;
    std::string err;
    const std::string base = testdata("small16/000000");
    REQUIRE(mrt::tools::read_pgm(base + ".pgm", r.img, err));
    REQUIRE(mrt::tools::read_truth(base + ".json", r.truth, err));
    return r;
  }();
  return f;
}

void require_same_info(const mrt_frame_info &a, const mrt_frame_info &b) {
  CHECK(a.flags == b.flags);
  CHECK(a.candidates == b.candidates);
  CHECK(a.clusters == b.clusters);
  CHECK(a.robots == b.robots);
  CHECK(std::memcmp(a.rejected, b.rejected, sizeof a.rejected) == 0);
  CHECK(a.unknown_ids == b.unknown_ids);
  CHECK(a.radius_median_px == b.radius_median_px);
  CHECK(a.white_balanced_regions == b.white_balanced_regions);
}

bool contains(const char *text, const char *part) { return std::strstr(text, part) != nullptr; }

// How many clusters the tracker's last tracked frame rejected (capacity 0
// asks: MRT_CAPACITY_TOO_SMALL when there are any).
size_t rejection_count(const mrt_tracker *t) {
  size_t n = 0;
  const mrt_status s = mrt_tracker_rejections(t, nullptr, 0, &n);
  CHECK((s == MRT_SUCCESS) == (n == 0));
  CHECK((s == MRT_SUCCESS || s == MRT_CAPACITY_TOO_SMALL));
  return n;
}

}  // namespace

TEST_CASE("a context destroyed before its tracker: the tracker still tracks, and frees it last", "[promises]") {
  const Frame &f = small16();
  const mrt_params p = small16_params();
  const std::vector<mrt_pose> want = track(make_tracker(p).get(), f.img.pixels);
  REQUIRE(want.size() == f.truth.robots.size());

  const char *spec = std::getenv("MRT_TEST_DEVICE");
  mrt_context *ctx = nullptr;
  REQUIRE(mrt_context_create(spec ? spec : "pocl", &ctx) == MRT_SUCCESS);
  mrt_tracker *a = nullptr, *b = nullptr;
  REQUIRE(mrt_tracker_create(ctx, &p, &a) == MRT_SUCCESS);
  REQUIRE(mrt_tracker_create(ctx, &p, &b) == MRT_SUCCESS);
  mrt_context_destroy(ctx);  // before its trackers: the device, queue and kernels live on
  require_same_poses(track(a, f.img.pixels), want);
  mrt_tracker_destroy(a);
  // The last tracker still has them after the first one is gone.
  CHECK(mrt_tracker_warm_up(b) == MRT_SUCCESS);
  require_same_poses(track(b, f.img.pixels), want);
  mrt_tracker_destroy(b);
}

TEST_CASE("a frame buffer larger than the frame is taken, and only the frame is read", "[promises]") {
  const Frame &f = small16();
  Tracker t = make_tracker(small16_params());
  const std::vector<mrt_pose> want = track(t.get(), f.img.pixels);
  std::vector<uint8_t> larger = f.img.pixels;
  larger.resize(larger.size() + 4096, 0xFF);  // bytes past the frame: would be ring-red clutter if read
  std::vector<mrt_pose> got(64);
  size_t n = 0;
  const mrt_status s = mrt_track_frame(t.get(), larger.data(), larger.size(), got.data(), got.size(), &n, nullptr);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  got.resize(n);
  require_same_poses(got, want);
  // The least the header asks for: the last row without its stride padding.
  mrt_params p = small16_params();
  p.stride = p.width + 6;
  Tracker padded = make_tracker(p);
  std::vector<uint8_t> rows(size_t(p.stride) * (p.height - 1) + p.width, 0);
  for (int y = 0; y < p.height; ++y)
    std::memcpy(&rows[size_t(y) * p.stride], &f.img.pixels[size_t(y) * p.width], size_t(p.width));
  require_same_poses(track(padded.get(), rows), want);
  CHECK(mrt_track_frame(padded.get(), rows.data(), rows.size() - 1, got.data(), got.size(), &n, nullptr) ==
        MRT_INVALID_BUFFER_SIZE);
  CHECK(contains(mrt_last_error(), "needs"));
}

TEST_CASE("mrt_last_error: set by every failing call, cleared by every successful call that returns a status",
          "[promises]") {
  const Frame &f = small16();
  Tracker t = make_tracker(small16_params());
  std::vector<mrt_pose> poses(64);
  size_t n = 0;
  mrt_bayer bayer;
  CHECK(mrt_bayer_parse("XXXX", &bayer) == MRT_INVALID_BAYER_PATTERN);
  CHECK(contains(mrt_last_error(), "XXXX"));
  CHECK(mrt_bayer_parse("rggb", &bayer) == MRT_SUCCESS);
  CHECK(std::string(mrt_last_error()).empty());

  CHECK(mrt_track_frame(t.get(), f.img.pixels.data(), 10, poses.data(), poses.size(), &n, nullptr) ==
        MRT_INVALID_BUFFER_SIZE);
  const std::string failed = mrt_last_error();
  CHECK(!failed.empty());
  // Calls that return no status leave it as it was.
  (void)mrt_status_string(MRT_SUCCESS);
  mrt_params q;
  mrt_params_default(&q);
  mrt_tracker_destroy(nullptr);
  CHECK(failed == mrt_last_error());
  CHECK(mrt_track_frame(t.get(), f.img.pixels.data(), f.img.pixels.size(), poses.data(), poses.size(), &n,
                        nullptr) == MRT_SUCCESS);
  CHECK(std::string(mrt_last_error()).empty());

  CHECK(mrt_track_frame(t.get(), f.img.pixels.data(), f.img.pixels.size(), poses.data(), 3, &n, nullptr) ==
        MRT_CAPACITY_TOO_SMALL);
  CHECK(contains(mrt_last_error(), "holds 3"));
  mrt_timings tm;
  CHECK(mrt_tracker_timings(t.get(), &tm) == MRT_SUCCESS);
  CHECK(std::string(mrt_last_error()).empty());
  CHECK(mrt_tracker_timings(t.get(), nullptr) == MRT_INVALID_VALUE);
  CHECK(contains(mrt_last_error(), "out is NULL"));
}

TEST_CASE("MRT_CAPACITY_TOO_SMALL counts as tracked; other failures leave timings and rejections as they were",
          "[promises]") {
  const Frame &f = small16();
  Tracker t = make_tracker(small16_params());
  std::vector<uint8_t> grey(f.img.pixels.size(), 90);
  size_t n = 0;
  REQUIRE(mrt_track_frame(t.get(), grey.data(), grey.size(), nullptr, 0, &n, nullptr) == MRT_SUCCESS);
  mrt_timings grey_tm;
  REQUIRE(mrt_tracker_timings(t.get(), &grey_tm) == MRT_SUCCESS);

  std::vector<mrt_pose> poses(2);
  mrt_frame_info info{};
  REQUIRE(mrt_track_frame(t.get(), f.img.pixels.data(), f.img.pixels.size(), poses.data(), 2, &n, &info) ==
          MRT_CAPACITY_TOO_SMALL);
  CHECK(n == f.truth.robots.size());
  CHECK(info.robots == n);  // the frame was tracked in full
  mrt_timings tm;
  REQUIRE(mrt_tracker_timings(t.get(), &tm) == MRT_SUCCESS);
  CHECK(tm.total_ms > 0);
  CHECK(std::memcmp(&tm, &grey_tm, sizeof tm) != 0);  // this frame's, not the grey one's
  const size_t rejected = rejection_count(t.get());

  // A call that fails before tracking changes neither.
  mrt_frame_info untouched = info;
  CHECK(mrt_track_frame(t.get(), f.img.pixels.data(), 1, poses.data(), 2, &n, &untouched) ==
        MRT_INVALID_BUFFER_SIZE);
  mrt_timings after;
  REQUIRE(mrt_tracker_timings(t.get(), &after) == MRT_SUCCESS);
  CHECK(std::memcmp(&tm, &after, sizeof tm) == 0);
  CHECK(std::memcmp(&untouched, &info, sizeof info) == 0);
  CHECK(rejection_count(t.get()) == rejected);
}

TEST_CASE("radius bounds: MRT_RADIUS_MIN_PX at full resolution, MRT_RADIUS_MIN_DOWNSCALED_PX with downscale",
          "[promises]") {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 256;
  p.height = 128;
  p.radius_px = MRT_RADIUS_MIN_PX;
  p.radius_min_px = p.radius_max_px = 0;
  mrt_tracker *t = nullptr;
  CHECK(p.downscale == 1);
  CHECK(mrt_tracker_create(shared_context(), &p, &t) == MRT_INVALID_PARAMETER);
  CHECK(t == nullptr);
  CHECK(contains(mrt_last_error(), "radius_px"));
  CHECK(contains(mrt_last_error(), "downscale"));
  p.radius_px = MRT_RADIUS_MIN_DOWNSCALED_PX;
  make_tracker(p);
  p.radius_px = MRT_RADIUS_MIN_PX;
  p.downscale = 0;
  make_tracker(p);
  p.radius_px = MRT_RADIUS_MIN_PX - 0.5f;
  CHECK(mrt_tracker_create(shared_context(), &p, &t) == MRT_INVALID_PARAMETER);
  CHECK(contains(mrt_last_error(), "radius_px"));
}

TEST_CASE("warm-up: a bad tracker fails cleanly, a warmed-up tracker tracks as a cold one", "[promises][warm-up]") {
  CHECK(mrt_tracker_warm_up(nullptr) == MRT_INVALID_VALUE);
  CHECK(contains(mrt_last_error(), "mrt_tracker_warm_up: tracker is NULL"));

  const Frame &f = small16();
  for (const mrt_detector detector : {MRT_DETECTOR_CSW, MRT_DETECTOR_CHT}) {
    mrt_params p = small16_params();
    p.detector = detector;
    Tracker cold = make_tracker(p), warm = make_tracker(p);
    REQUIRE(mrt_tracker_warm_up(warm.get()) == MRT_SUCCESS);
    CHECK(std::string(mrt_last_error()).empty());
    mrt_timings tm;
    CHECK(mrt_tracker_timings(warm.get(), &tm) == MRT_INVALID_VALUE);  // warm-up tracks no frame
    REQUIRE(mrt_tracker_warm_up(warm.get()) == MRT_SUCCESS);           // twice is fine
    mrt_frame_info cold_info{}, warm_info{};
    const auto want = track(cold.get(), f.img.pixels, &cold_info);
    const auto got = track(warm.get(), f.img.pixels, &warm_info);
    CHECK(got.size() == f.truth.robots.size());
    require_same_poses(got, want);
    require_same_info(warm_info, cold_info);
    // Warm-up between frames changes nothing either.
    REQUIRE(mrt_tracker_warm_up(warm.get()) == MRT_SUCCESS);
    require_same_poses(track(warm.get(), f.img.pixels, &warm_info), want);
    require_same_info(warm_info, cold_info);
  }
  // A tracker that measures its radius warms up its first guess's detector.
  mrt_params p = small16_params();
  p.radius_px = 0;
  Tracker measuring = make_tracker(p);
  CHECK(mrt_tracker_warm_up(measuring.get()) == MRT_SUCCESS);
  mrt_frame_info info{};
  CHECK(track(measuring.get(), f.img.pixels, &info).size() == f.truth.robots.size());
  CHECK((info.flags & MRT_FLAG_RADIUS_UNKNOWN) == 0);
}

namespace {
// Runs the body in a fresh temporary working directory, and back.
struct TempCwd {
  std::string old, dir;
  TempCwd() {
    char buf[4096];
    REQUIRE(getcwd(buf, sizeof buf));
    old = buf;
    char tmpl[] = "/tmp/mrt-spec-XXXXXX";
    REQUIRE(mkdtemp(tmpl));
    dir = tmpl;
    REQUIRE(chdir(dir.c_str()) == 0);
  }
  ~TempCwd() {
    if (chdir(old.c_str()) != 0) std::perror("chdir back");
    for (const char *n : {"pocl", "gpu", "k.bin"}) std::remove((dir + "/" + n).c_str());
    rmdir(dir.c_str());
  }
};

void touch(const char *name, const char *text) {
  FILE *f = std::fopen(name, "w");
  REQUIRE(f);
  std::fputs(text, f);
  std::fclose(f);
}
}  // namespace

TEST_CASE("device specs: files only by a '/' or binary:, never 'pocl' or 'gpu'", "[promises][spec]") {
  TempCwd cwd;
  touch("pocl", "not a program binary");
  touch("gpu", "not a program binary");
  mrt_context *c = nullptr;
  // A file named pocl in the working directory: "pocl" is still the device.
  REQUIRE(mrt_context_create("pocl", &c) == MRT_SUCCESS);
  CHECK(contains(mrt_context_device_name(c), "Portable Computing Language"));
  mrt_context_destroy(c);
  // "gpu" is a device type here (there is none), never the file.
  c = reinterpret_cast<mrt_context *>(0x1);
  CHECK(mrt_context_create("gpu", &c) == MRT_DEVICE_NOT_FOUND);
  CHECK(c == nullptr);
  // The same file named as a path is a binary, and this one is refused as such.
  CHECK(mrt_context_create("./pocl", &c) == MRT_INVALID_BINARY);
  CHECK(contains(mrt_last_error(), "./pocl"));
  CHECK(mrt_context_create("binary:pocl", &c) == MRT_INVALID_BINARY);
  // A path that does not exist: an I/O error naming the file.
  CHECK(mrt_context_create("./no-such-kernels.aocx", &c) == MRT_IO_ERROR);
  CHECK(contains(mrt_last_error(), "./no-such-kernels.aocx"));
  CHECK(contains(mrt_last_error(), "No such file"));
  CHECK(mrt_context_create("binary:no-such.bin", &c) == MRT_IO_ERROR);
  CHECK(contains(mrt_last_error(), "no-such.bin"));
  CHECK(mrt_context_create("binary:", &c) == MRT_IO_ERROR);
  CHECK(mrt_context_create((cwd.dir + "/").c_str(), &c) == MRT_IO_ERROR);  // a folder
  CHECK(c == nullptr);
}
