// Bad input to every mrt_filter_* call: the right status, a message naming
// the field, no crash, and a filter left as it was.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "mrt/mrt.h"

namespace {

bool error_names(const char *what) { return std::string(mrt_last_error()).find(what) != std::string::npos; }

mrt_pose pose_at(float x, float y, int id) { return mrt_pose{x, y, 0.0f, id, MRT_COLOR_RED, 0.9f, 13.0f, NAN, NAN, NAN, -1, 0}; }

struct Filter {
  Filter() {
    mrt_filter_params p;
    mrt_filter_params_default(&p);
    REQUIRE(mrt_filter_create(&p, &f) == MRT_SUCCESS);
  }
  ~Filter() { mrt_filter_destroy(f); }
  std::vector<mrt_track> tracks() const {
    std::vector<mrt_track> out(64);
    size_t n = 0;
    REQUIRE(mrt_filter_tracks(f, out.data(), out.size(), &n) == MRT_SUCCESS);
    out.resize(n);
    return out;
  }
  mrt_filter *f = nullptr;
};

}  // namespace

TEST_CASE("filter defaults are the ones mrt.h documents") {
  mrt_filter_params p;
  mrt_filter_params_default(&p);
  CHECK(p.max_speed == 700);
  CHECK(p.max_acceleration == 20000);
  CHECK(p.gate_sigmas == 4);
  CHECK(p.position_noise == 0.15);
  CHECK(p.heading_noise == 0.02);
  CHECK(p.acceleration_noise == 800);
  CHECK(p.angular_acceleration_noise == 40);
  CHECK(p.coast_s == 0.5);
  CHECK(p.tentative_coast_s == 0.1);
  CHECK(p.confirm_hits == 3);
  CHECK(p.max_tracks == 1024);
  CHECK(p.id_memory_s == 1.0);
  CHECK(p.id_min_support == 0.5);
  CHECK(p.id_switch_ratio == 2.0);
  CHECK(p.id_mismatch_cost == 9);
  mrt_filter_params_default(nullptr);  // ignored, like the other *_default calls
}

TEST_CASE("filter parameters out of range are refused, naming the field") {
  mrt_filter *f = reinterpret_cast<mrt_filter *>(0x1);
  CHECK(mrt_filter_create(nullptr, &f) == MRT_INVALID_VALUE);
  CHECK(f == nullptr);
  mrt_filter_params p;
  mrt_filter_params_default(&p);
  CHECK(mrt_filter_create(&p, nullptr) == MRT_INVALID_VALUE);
  struct Case {
    const char *field;
    void (*spoil)(mrt_filter_params &);
  };
  const Case cases[] = {
      {"max_speed", [](mrt_filter_params &q) { q.max_speed = 0; }},
      {"max_speed", [](mrt_filter_params &q) { q.max_speed = 1e300; }},
      {"coast_s", [](mrt_filter_params &q) { q.coast_s = 7200; }},
      {"max_acceleration", [](mrt_filter_params &q) { q.max_acceleration = std::nan(""); }},
      {"gate_sigmas", [](mrt_filter_params &q) { q.gate_sigmas = -1; }},
      {"position_noise", [](mrt_filter_params &q) { q.position_noise = std::numeric_limits<double>::infinity(); }},
      {"heading_noise", [](mrt_filter_params &q) { q.heading_noise = 0; }},
      {"acceleration_noise", [](mrt_filter_params &q) { q.acceleration_noise = -3; }},
      {"angular_acceleration_noise", [](mrt_filter_params &q) { q.angular_acceleration_noise = 0; }},
      {"coast_s", [](mrt_filter_params &q) { q.coast_s = 0; }},
      {"tentative_coast_s", [](mrt_filter_params &q) { q.tentative_coast_s = std::nan(""); }},
      {"id_memory_s", [](mrt_filter_params &q) { q.id_memory_s = 0; }},
      {"id_min_support", [](mrt_filter_params &q) { q.id_min_support = -0.5; }},
      {"id_switch_ratio", [](mrt_filter_params &q) { q.id_switch_ratio = 0.5; }},
      {"id_mismatch_cost", [](mrt_filter_params &q) { q.id_mismatch_cost = -1; }},
      {"confirm_hits", [](mrt_filter_params &q) { q.confirm_hits = 0; }},
      {"max_tracks", [](mrt_filter_params &q) { q.max_tracks = 0; }},
  };
  for (const Case &c : cases) {
    INFO(c.field);
    mrt_filter_params bad = p;
    c.spoil(bad);
    f = reinterpret_cast<mrt_filter *>(0x1);
    CHECK(mrt_filter_create(&bad, &f) == MRT_INVALID_PARAMETER);
    CHECK(f == nullptr);
    CHECK(error_names(c.field));
  }
}

TEST_CASE("bad poses and timestamps leave the filter as it was") {
  Filter filter;
  const mrt_pose one = pose_at(100, 100, 5);
  REQUIRE(mrt_filter_update(filter.f, &one, 1, 1.0) == MRT_SUCCESS);
  const std::vector<mrt_track> before = filter.tracks();
  REQUIRE(before.size() == 1);

  CHECK(mrt_filter_update(nullptr, &one, 1, 2.0) == MRT_INVALID_VALUE);
  CHECK(mrt_filter_update(filter.f, nullptr, 1, 2.0) == MRT_INVALID_VALUE);
  CHECK(error_names("poses is NULL"));
  CHECK(mrt_filter_update(filter.f, &one, 1, 1.0) == MRT_INVALID_VALUE);
  CHECK(error_names("timestamp_s"));
  CHECK(mrt_filter_update(filter.f, &one, 1, 0.5) == MRT_INVALID_VALUE);
  CHECK(error_names("timestamp_s"));
  CHECK(mrt_filter_update(filter.f, &one, 1, std::nan("")) == MRT_INVALID_VALUE);
  CHECK(error_names("timestamp_s"));

  struct Case {
    const char *field;
    void (*spoil)(mrt_pose &);
  };
  const Case cases[] = {
      {"poses[1].x", [](mrt_pose &q) { q.x = NAN; }},
      {"poses[1].y", [](mrt_pose &q) { q.y = INFINITY; }},
      {"poses[1].x", [](mrt_pose &q) { q.x = 3e7f; }},
      {"poses[1].y", [](mrt_pose &q) { q.y = -1e30f; }},
      {"poses[1].heading", [](mrt_pose &q) { q.heading = -INFINITY; }},
      {"poses[1].id", [](mrt_pose &q) { q.id = 128; }},
      {"poses[1].id", [](mrt_pose &q) { q.id = -2; }},
      {"poses[1].confidence", [](mrt_pose &q) { q.confidence = 1.5f; }},
      {"poses[1].confidence", [](mrt_pose &q) { q.confidence = NAN; }},
      {"poses[1].color", [](mrt_pose &q) { q.color = static_cast<mrt_color>(7); }},
  };
  for (const Case &c : cases) {
    INFO(c.field);
    mrt_pose frame[2] = {pose_at(101, 100, 5), pose_at(500, 500, 6)};
    c.spoil(frame[1]);
    CHECK(mrt_filter_update(filter.f, frame, 2, 2.0) == MRT_INVALID_VALUE);
    CHECK(error_names(c.field));
  }
  // Nothing moved: same tracks, same time.
  const std::vector<mrt_track> after = filter.tracks();
  REQUIRE(after.size() == before.size());
  CHECK(after[0].x == before[0].x);
  CHECK(after[0].age_s == before[0].age_s);
  // A NaN heading is "no heading", not an error.
  mrt_pose no_heading = pose_at(101, 100, 5);
  no_heading.heading = NAN;
  CHECK(mrt_filter_update(filter.f, &no_heading, 1, 2.0) == MRT_SUCCESS);
  // An empty frame is a frame.
  CHECK(mrt_filter_update(filter.f, nullptr, 0, 3.0) == MRT_SUCCESS);
}

TEST_CASE("mrt_filter_tracks: NULL arguments and a small array") {
  Filter filter;
  const mrt_pose frame[3] = {pose_at(100, 100, 1), pose_at(300, 100, 2), pose_at(500, 100, 3)};
  REQUIRE(mrt_filter_update(filter.f, frame, 3, 0.0) == MRT_SUCCESS);
  size_t n = 99;
  mrt_track out[2];
  CHECK(mrt_filter_tracks(nullptr, out, 2, &n) == MRT_INVALID_VALUE);
  CHECK(mrt_filter_tracks(filter.f, out, 2, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_filter_tracks(filter.f, nullptr, 2, &n) == MRT_INVALID_VALUE);
  CHECK(mrt_filter_tracks(filter.f, nullptr, 0, &n) == MRT_CAPACITY_TOO_SMALL);
  CHECK(n == 3);
  CHECK(mrt_filter_tracks(filter.f, out, 2, &n) == MRT_CAPACITY_TOO_SMALL);
  CHECK(n == 3);
  CHECK(out[0].track == 1);
  CHECK(out[1].track == 2);
  CHECK(error_names("3 tracks"));
  mrt_filter_destroy(nullptr);  // like free(NULL)
}

TEST_CASE("a track: heading wrapped, visibility falls while it coasts, then it ends") {
  Filter filter;
  // One robot at 300 px/s along +x, heading near pi, turning through it.
  for (int f = 0; f < 30; ++f) {
    mrt_pose p = pose_at(100 + 10.0f * f, 200, 9);
    p.heading = float(std::remainder(3.0 + 0.02 * f, 2 * M_PI));
    REQUIRE(mrt_filter_update(filter.f, &p, 1, f / 30.0) == MRT_SUCCESS);
  }
  std::vector<mrt_track> t = filter.tracks();
  REQUIRE(t.size() == 1);
  CHECK(t[0].id == 9);
  CHECK(t[0].confirmed == 1);
  CHECK(t[0].visibility == 1.0f);
  CHECK(t[0].vx == Approx(300).margin(3));
  CHECK(std::abs(t[0].vy) < 3);
  CHECK(t[0].omega == Approx(0.6).margin(0.05));
  CHECK(std::abs(std::remainder(t[0].heading - (3.0 + 0.58), 2 * M_PI)) < 0.02);
  CHECK(t[0].heading > -float(M_PI));
  CHECK(t[0].heading <= float(M_PI));
  // Unseen: it coasts on at its velocity, visibility falling, for coast_s.
  REQUIRE(mrt_filter_update(filter.f, nullptr, 0, 30 / 30.0 + 0.25) == MRT_SUCCESS);
  t = filter.tracks();
  REQUIRE(t.size() == 1);
  CHECK(t[0].visibility == Approx(0.5).margin(0.07));
  CHECK(t[0].since_seen_s == Approx(0.25 + 1 / 30.0).margin(1e-4));
  CHECK(t[0].x == Approx(100 + 290 + 300 * (0.25 + 1 / 30.0)).margin(3));
  REQUIRE(mrt_filter_update(filter.f, nullptr, 0, 30 / 30.0 + 0.6) == MRT_SUCCESS);
  CHECK(filter.tracks().empty());
}

TEST_CASE("IDs: a misread or an unknown read never moves a track's ID; two tracks never report one ID") {
  Filter filter;
  for (int f = 0; f < 20; ++f) {
    // Robot A reads 7, robot B (touching A) reads 8, except that at frame 10
    // A reads 8 and at frame 11 B reads -1, at 12 both read 7.
    int a = 7, b = 8;
    if (f == 10) a = 8;
    if (f == 11) b = MRT_ID_UNKNOWN;
    if (f == 12) a = b = 7;
    const mrt_pose frame[2] = {pose_at(100 + 5.0f * f, 100, a), pose_at(100 + 5.0f * f, 126, b)};
    REQUIRE(mrt_filter_update(filter.f, frame, 2, f / 30.0) == MRT_SUCCESS);
    const std::vector<mrt_track> t = filter.tracks();
    REQUIRE(t.size() == 2);
    INFO("frame " << f);
    CHECK(t[0].id == 7);
    CHECK(t[1].id == 8);
  }
  // A new track whose reads are all an ID another track holds better
  // reports none.
  Filter second;
  for (int f = 0; f < 10; ++f) {
    std::vector<mrt_pose> frame = {pose_at(100, 100, 3)};
    if (f >= 5) frame.push_back(pose_at(600, 600, 3));  // a second robot misread as 3, from frame 5
    REQUIRE(mrt_filter_update(second.f, frame.data(), frame.size(), f / 30.0) == MRT_SUCCESS);
  }
  const std::vector<mrt_track> t = second.tracks();
  REQUIRE(t.size() == 2);
  CHECK(t[0].id == 3);
  CHECK(t[1].id == MRT_ID_UNKNOWN);
}

TEST_CASE("an ID held by several tracks: the best supported keeps it, the others take their next best IDs strongest first") {
  // Three robots far apart. A reads 5 throughout. B reads 9 twice, then 5:
  // it comes to hold 5 with 9 as its next best. C does the same later, so
  // it holds 5 and 9 with less support than B. A keeps 5 (most support), B
  // gets 9 (free, and B ranks before C), C gets nothing (9 is B's now).
  Filter filter;
  for (int f = 0; f < 12; ++f) {
    const int b = f < 2 ? 9 : 5, c = f < 5 ? MRT_ID_UNKNOWN : f < 7 ? 9 : 5;
    const mrt_pose frame[3] = {pose_at(100, 100, 5), pose_at(600, 600, b), pose_at(1100, 1100, c)};
    REQUIRE(mrt_filter_update(filter.f, frame, 3, f / 30.0) == MRT_SUCCESS);
  }
  std::vector<mrt_track> t = filter.tracks();
  REQUIRE(t.size() == 3);
  CHECK(t[0].id == 5);
  CHECK(t[1].id == 9);
  CHECK(t[2].id == MRT_ID_UNKNOWN);
  CHECK(t[0].id_support > t[1].id_support);

  // A tie (two robots read alike from the first frame) goes to the track
  // made first, every frame.
  Filter tie;
  for (int f = 0; f < 6; ++f) {
    const mrt_pose frame[2] = {pose_at(100, 100, 4), pose_at(600, 600, 4)};
    REQUIRE(mrt_filter_update(tie.f, frame, 2, f / 30.0) == MRT_SUCCESS);
    t = tie.tracks();
    REQUIRE(t.size() == 2);
    INFO("frame " << f);
    CHECK(t[0].track < t[1].track);
    CHECK(t[0].id == 4);
    CHECK(t[1].id == MRT_ID_UNKNOWN);
  }
}

TEST_CASE("a robot reversed by a wall within one frame keeps its track and ID") {
  // 340 px/s down to a wall at y = 500, back up at the same speed, the wall
  // hit just after a frame: the next pose is 18 px off the
  // constant-velocity prediction (as in the rendered sequences), past
  // the acceleration gate, but the pose reads the track's ID within the
  // largest speed's reach, so the track takes it (FilterConfig::
  // reacquire_by_id) and restarts its velocity from there.
  Filter filter;
  const double fps = 30, speed = 340, wall = 500;
  const int bounce_frame = 12;
  uint32_t number = 0;
  for (int k = 0; k < 24; ++k) {
    const double t = k / fps;
    // The wall is hit 0.9 frame before bounce_frame.
    const double t_hit = (bounce_frame - 0.9) / fps;
    const double y = wall - speed * std::fabs(t - t_hit);
    mrt_pose p = pose_at(300.0f, float(y), 5);
    p.heading = float(t < t_hit ? 1.5707963 : -1.5707963);
    REQUIRE(mrt_filter_update(filter.f, &p, 1, t) == MRT_SUCCESS);
    const std::vector<mrt_track> tr = filter.tracks();
    INFO("frame " << k);
    REQUIRE(tr.size() == 1);
    if (k == 0) number = tr[0].track;
    CHECK(tr[0].track == number);
    if (k >= 3) CHECK(tr[0].id == 5);
    CHECK(std::fabs(tr[0].y - y) < 1.0);
    if (k >= bounce_frame + 3) CHECK(std::fabs(tr[0].vy + speed) < 0.1 * speed);
  }
}

TEST_CASE("filter structs can grow: an older, smaller pose and track still work; bad sizes are refused") {
  // An "old" program's pose: the fields up to confidence (no radius), and
  // its tracks up to hits (no confirmed, id_support).
  struct OldPose {
    float x, y, heading;
    int id;
    mrt_color color;
    float confidence;
  };
  struct OldTrack {
    uint32_t track;
    int id;
    mrt_color color;
    float x, y, heading, vx, vy, omega, visibility, age_s, since_seen_s;
    uint32_t hits;
  };
  mrt_filter_params p;
  mrt_filter_params_default(&p);
  CHECK(p.struct_size == sizeof(mrt_filter_params));
  CHECK(p.pose_size == sizeof(mrt_pose));
  CHECK(p.track_size == sizeof(mrt_track));
  p.pose_size = sizeof(OldPose);
  p.track_size = sizeof(OldTrack);
  mrt_filter *f = nullptr;
  REQUIRE(mrt_filter_create(&p, &f) == MRT_SUCCESS);
  OldPose poses[2] = {{100, 100, 0, 3, MRT_COLOR_RED, 0.9f}, {200, 100, 0, 4, MRT_COLOR_RED, 0.9f}};
  for (int k = 0; k < 5; ++k) {
    poses[0].x = poses[1].x = float(100 + 5 * k);
    poses[1].x += 100;
    REQUIRE(mrt_filter_update(f, reinterpret_cast<const mrt_pose *>(poses), 2, k / 30.0) == MRT_SUCCESS);
  }
  // One more element than the tracks: the guard must stay untouched.
  OldTrack out[3];
  std::memset(out, 0xab, sizeof out);
  size_t n = 0;
  REQUIRE(mrt_filter_tracks(f, reinterpret_cast<mrt_track *>(out), 2, &n) == MRT_SUCCESS);
  REQUIRE(n == 2);
  CHECK(out[0].id == 3);
  CHECK(out[1].id == 4);
  CHECK(std::fabs(out[0].x - 120) < 0.5f);
  CHECK(std::fabs(out[1].x - 220) < 0.5f);
  CHECK(out[0].hits == 5);
  const unsigned char *guard = reinterpret_cast<const unsigned char *>(&out[2]);
  for (size_t i = 0; i < sizeof(OldTrack); ++i) CHECK(guard[i] == 0xab);
  mrt_filter_destroy(f);

  const struct {
    const char *field;
    void (*spoil)(mrt_filter_params &);
  } bad[] = {
      {"struct_size", [](mrt_filter_params &q) { q.struct_size = 0; }},
      {"struct_size", [](mrt_filter_params &q) { q.struct_size = sizeof(mrt_filter_params) + 8; }},
      {"pose_size", [](mrt_filter_params &q) { q.pose_size = 4; }},
      {"pose_size", [](mrt_filter_params &q) { q.pose_size = sizeof(mrt_pose) + 4; }},
      {"track_size", [](mrt_filter_params &q) { q.track_size = 6; }},
  };
  for (const auto &b : bad) {
    mrt_filter_params q;
    mrt_filter_params_default(&q);
    b.spoil(q);
    INFO(b.field);
    f = reinterpret_cast<mrt_filter *>(0x1);
    CHECK(mrt_filter_create(&q, &f) == MRT_INVALID_PARAMETER);
    CHECK(f == nullptr);
    CHECK(error_names(b.field));
  }
  // A params struct of an older header: the fields past its struct_size
  // take their defaults.
  mrt_filter_params older;
  std::memset(&older, 0, sizeof older);
  mrt_filter_params_default_sized(&older, offsetof(mrt_filter_params, gate_sigmas));
  older.pose_size = sizeof(mrt_pose);
  older.track_size = sizeof(mrt_track);
  CHECK(older.gate_sigmas == 0);  // not written: past the old struct
  REQUIRE(mrt_filter_create(&older, &f) == MRT_SUCCESS);
  mrt_filter_destroy(f);
}
