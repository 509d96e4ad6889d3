// mrt-fuse (tools/fuse): the world-frame assembly and the merge of
// overlapping cameras as units, then several hosts in processes: two or
// three mrt-publish processes, each one host's camera, sending SSL-Vision
// detection packets at 30 fps to 127.0.0.1, and mrt-fuse tracking them all.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include "live_test_util.hpp"
#include "world_frame.hpp"

using namespace live_test;
using mrt::fuse::CameraFrame;
using mrt::fuse::WorldFrame;

namespace {

mrt_pose pose(float x, float y, int id, float conf = 0.9f, mrt_color color = MRT_COLOR_RED) {
  mrt_pose p{};
  p.x = x;
  p.y = y;
  p.heading = 0.5f;
  p.id = id;
  p.color = color;
  p.confidence = conf;
  return p;
}

CameraFrame camera_frame(uint32_t camera, uint32_t frame, double t, std::vector<mrt_pose> robots = {}) {
  CameraFrame f;
  f.camera_id = camera;
  f.frame_number = frame;
  f.t_capture = t;
  f.robots = std::move(robots);
  return f;
}

// A port on 127.0.0.1 free a moment ago (bound and released).
uint16_t free_udp_port() { return LoopbackReceiver(1).port; }

// The scene: robots driving circles on the field, in mm (y up), per frame.
struct TruthRobot {
  int id;
  double x, y, heading;
};
constexpr int kRobots = 12;
constexpr int kFrames = 45;
constexpr double kFps = 30;
std::vector<TruthRobot> scene(int frame) {
  std::vector<TruthRobot> out;
  const double t = frame / kFps;
  for (int i = 0; i < kRobots; ++i) {
    // Centres on a 4 x 3 grid over 3.6 m x 2.4 m; radius 250 mm at 1.2 rad/s
    // (0.3 m/s), every third robot faster.
    const double cx = -1350 + 900.0 * (i % 4), cy = -800 + 800.0 * (i / 4);
    const double w = (i % 3 == 0 ? 3.0 : 1.2) * (i % 2 ? 1 : -1);
    const double a = w * t + i;
    out.push_back({i, cx + 250 * std::cos(a), cy + 250 * std::sin(a), a + (w > 0 ? M_PI / 2 : -M_PI / 2)});
  }
  return out;
}

// Which host's camera sees a field point.
using View = bool (*)(double x, double y);

// One host's pose lines: its camera's view of the scene with 1 mm of
// independent noise per camera, in mrt-publish's pixel input with
// --publish-scale 1 --publish-origin 0,0 (field x = px, field y = -py,
// SSL orientation = -heading).
void write_host_lines(const std::string& path, View sees, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 1.0);
  std::ofstream out(path);
  for (int f = 0; f < kFrames; ++f) {
    nlohmann::json robots = nlohmann::json::array();
    for (const auto& r : scene(f)) {
      if (!sees(r.x, r.y)) continue;
      const double x = r.x + noise(rng), y = r.y + noise(rng);
      robots.push_back({{"id", r.id}, {"x", x}, {"y", -y}, {"heading", -r.heading}, {"confidence", 0.9}});
    }
    out << nlohmann::json({{"frame", f}, {"robots", robots}}).dump() << "\n";
  }
}

struct FusedRun {
  std::vector<nlohmann::json> lines;
  std::string err;
};

// mrt-fuse with --json, and one mrt-publish per host, all on 127.0.0.1.
FusedRun run_hosts(const std::vector<View>& views) {
  TempDir tmp;
  const uint16_t port = free_udp_port();
  const std::string listen = "127.0.0.1:" + std::to_string(port);
  Child fuse({env_or_die("MRT_FUSE_BIN"), "--listen", listen, "--no-publish", "--json", "--idle-exit", "1.5",
              "--cameras", std::to_string(views.size())},
             tmp / "fuse.out", tmp / "fuse.err");
  // Every host's first frame 0.5 s from now: mrt-fuse's socket is bound by
  // then, and the hosts' cameras share one clock as PTP-synchronised
  // cameras do (frame k of each is captured at start + k / 30 s).
  timeval now{};
  ::gettimeofday(&now, nullptr);
  char start_at[64];
  std::snprintf(start_at, sizeof start_at, "%.6f", static_cast<double>(now.tv_sec) + now.tv_usec * 1e-6 + 0.5);
  std::vector<std::unique_ptr<Child>> hosts;
  for (size_t h = 0; h < views.size(); ++h) {
    const std::string lines = tmp / ("host" + std::to_string(h) + ".jsonl");
    write_host_lines(lines, views[h], 100 + static_cast<uint32_t>(h));
    hosts.push_back(std::make_unique<Child>(
        std::vector<std::string>{env_or_die("MRT_PUBLISH_BIN"), "--publish", listen, "--publish-scale", "1",
                                 "--publish-origin", "0,0", "--publish-camera-id", std::to_string(h), "--pace",
                                 std::to_string(kFps), "--start-at", start_at},
        tmp / ("host" + std::to_string(h) + ".out"), tmp / ("host" + std::to_string(h) + ".err"), lines));
  }
  for (auto& h : hosts) REQUIRE(h->wait(30) == 0);
  REQUIRE(fuse.wait(30) == 0);
  return {json_lines(tmp / "fuse.out"), read_text(tmp / "fuse.err")};
}

struct FusedScore {
  int frames_scored = 0;
  int missing = 0, duplicates = 0, wrong_ids = 0;
  double sum_sq_mm = 0;
  int matched = 0;
  int all_cameras_frames = 0;
  double rms_mm() const { return std::sqrt(sum_sq_mm / std::max(1, matched)); }
};

// From the tenth world frame on: each truth robot's confirmed tracks within
// 50 mm (the marker radius), their IDs and errors.
FusedScore score(const FusedRun& run, size_t cameras) {
  FusedScore s;
  for (const auto& line : run.lines) {
    const auto& cams = line["cameras"];
    if (cams.size() == cameras) ++s.all_cameras_frames;
    const int frame = cams.at(0)["frame"].get<int>();
    for (const auto& c : cams) REQUIRE(c["frame"].get<int>() == frame);  // one instant per world frame
    if (frame < 10) continue;
    ++s.frames_scored;
    for (const auto& r : scene(frame)) {
      int near = 0;
      for (const auto& t : line["tracks"]) {
        if (!t["confirmed"].get<bool>()) continue;
        const double dx = t["x"].get<double>() - r.x, dy = t["y"].get<double>() - r.y;
        if (dx * dx + dy * dy > 50.0 * 50.0) continue;
        ++near;
        if (near == 1) {
          s.sum_sq_mm += dx * dx + dy * dy;
          ++s.matched;
          if (t["id"].get<int>() != r.id) ++s.wrong_ids;
        }
      }
      if (near == 0) ++s.missing;
      if (near > 1) s.duplicates += near - 1;
    }
  }
  return s;
}

}  // namespace

TEST_CASE("world frames gather one frame per camera of one instant", "[fuse]") {
  mrt::fuse::WorldFrameAssembler a(0.010, 3);
  CHECK(a.add(camera_frame(0, 1, 10.000)).empty());
  CHECK(a.add(camera_frame(1, 1, 10.004)).empty());
  auto done = a.add(camera_frame(2, 1, 10.008));  // the third camera closes it
  REQUIRE(done.size() == 1);
  CHECK(done[0].cameras.size() == 3);
  CHECK(done[0].t_capture == Approx(10.004));
  // A camera's next frame closes an open instant that another camera missed.
  CHECK(a.add(camera_frame(0, 2, 10.033)).empty());
  done = a.add(camera_frame(0, 3, 10.066));
  REQUIRE(done.size() == 1);
  CHECK(done[0].cameras.size() == 1);
  // Later than the tolerance from the open frame's first: the next instant.
  done = a.add(camera_frame(1, 3, 10.080));
  REQUIRE(done.size() == 1);
  CHECK(done[0].cameras[0].frame_number == 3);
  // A frame of an instant already closed arrives too late: dropped, counted.
  CHECK(a.add(camera_frame(2, 2, 10.040)).empty());
  CHECK(a.late_frames() == 1);
  auto rest = a.flush();
  REQUIRE(rest);
  CHECK(rest->cameras[0].camera_id == 1);
}

TEST_CASE("the measured tolerance is half the cameras' frame period", "[fuse]") {
  mrt::fuse::WorldFrameAssembler a(0, 2);
  CHECK(a.tolerance_s() == Approx(0.010));  // nothing measured yet
  for (int f = 0; f < 10; ++f) {
    a.add(camera_frame(0, f, 5 + f / 60.0));
    a.add(camera_frame(1, f, 5 + f / 60.0 + 0.003));
  }
  CHECK(a.tolerance_s() == Approx(0.5 / 60.0).epsilon(1e-6));
}

TEST_CASE("robots seen by two cameras merge into one; different robots do not", "[fuse]") {
  WorldFrame w;
  w.cameras.push_back(camera_frame(0, 1, 1.0, {pose(100, 200, 5, 0.9f), pose(1000, 0, 7), pose(2000, 0, -1)}));
  w.cameras.push_back(camera_frame(1, 1, 1.0,
                                   {pose(104, 197, 5, 0.3f),           // robot 5 again: merged, weighted
                                    pose(1010, 0, 8),                   // another ID at 10 mm: kept apart
                                    pose(2010, 5, 9),                   // unknown in camera 0: merged, takes 9
                                    pose(1000, 0, 7, 0.9f, MRT_COLOR_BLUE)}));  // other colour: kept apart
  const auto m = mrt::fuse::merge_cameras(w, mrt::fuse::MergeConfig{});
  CHECK(m.merged == 2);
  REQUIRE(m.robots.size() == 5);
  std::map<int, mrt_pose> by_id;
  int blue = 0;
  for (const auto& p : m.robots) {
    if (p.color == MRT_COLOR_BLUE) ++blue;
    else by_id[p.id] = p;
  }
  CHECK(blue == 1);
  REQUIRE(by_id.count(5));
  CHECK(by_id[5].x == Approx((0.9 * 100 + 0.3 * 104) / 1.2));
  CHECK(by_id[5].y == Approx((0.9 * 200 + 0.3 * 197) / 1.2));
  CHECK(by_id.count(7));
  CHECK(by_id.count(8));
  REQUIRE(by_id.count(9));
  CHECK(by_id[9].x == Approx(2005));
  // One camera's two robots never merge, however close.
  WorldFrame one;
  one.cameras.push_back(camera_frame(0, 1, 1.0, {pose(0, 0, -1), pose(3, 0, -1)}));
  CHECK(mrt::fuse::merge_cameras(one, mrt::fuse::MergeConfig{}).robots.size() == 2);
}

TEST_CASE("mrt-fuse: three hosts with overlapping cameras give each robot once, as one host does",
          "[fuse][publish]") {
  // Host 0 sees x < 300 mm; hosts 1 and 2 the right part, split at y = 0 with
  // 400 mm of overlap; the three overlap around x = 0.
  const std::vector<View> three = {[](double x, double) { return x < 300; },
                                   [](double x, double y) { return x > -300 && y < 200; },
                                   [](double x, double y) { return x > -300 && y > -200; }};
  const FusedRun fused = run_hosts(three);
  INFO(fused.err);
  const FusedScore s3 = score(fused, 3);
  CHECK(s3.frames_scored >= kFrames - 10 - 3);
  // Nearly every instant gathered all three hosts' frames.
  CHECK(s3.all_cameras_frames >= kFrames - 3);
  CHECK(s3.missing == 0);
  CHECK(s3.duplicates == 0);
  CHECK(s3.wrong_ids == 0);
  CHECK(fused.err.find("duplicate detections merged") != std::string::npos);

  const std::vector<View> one = {[](double, double) { return true; }};
  const FusedRun single = run_hosts(one);
  const FusedScore s1 = score(single, 1);
  CHECK(s1.missing == 0);
  CHECK(s1.duplicates == 0);
  // As accurate as one host seeing everything (each camera's noise is 1 mm
  // per axis; the overlap's mean is, if anything, better).
  INFO("fused RMS " << s3.rms_mm() << " mm, one host " << s1.rms_mm() << " mm");
  CHECK(s3.rms_mm() <= 1.2 * s1.rms_mm() + 0.2);
  CHECK(s1.rms_mm() < 3.0);
}
