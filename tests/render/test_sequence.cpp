// Rendered sequences (sequence_scene.hpp): the truth must describe motion a
// track filter can be tested on. Positions advance by the mean velocity
// within the turn model's error, speeds, turn rates and the walls hold, no
// two robots come closer than 2 R, touching pairs and seam crossings occur,
// IDs stay, and the injected faults are where the plan says, in the truth
// and in the image. (The library's decoder on these frames:
// test_sequence_decode.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "marker_renderer.hpp"
#include "sequence_scene.hpp"
#include "test_util.hpp"
#include "tile_lens.hpp"
#include "truth_json.hpp"

using namespace mrt::render;

namespace {

// Like shared/testdata/seq16: 30 frames of 768², 12 robots, 30 fps, up to
// 340 px/s, with faults at higher shares so that there are enough of them.
struct Seq16Like {
  SequenceSpec spec;
  LayoutSpec layout;
  Seq16Like() {
    spec.frames = 30;
    spec.exposure_ms = 4;
    spec.misprint_fraction = 0.03;
    spec.hide_fraction = 0.03;
    spec.seed = 7;
    layout.width = layout.height = 768;
    layout.robots = 12;
    layout.touching_fraction = 0.35;  // two pairs
    layout.distractors = 0;           // as mrt-render --sequence: robots would drive over them
  }
  Sequence make() const { return make_sequence(spec, layout, SceneSpec{}, MRT_BAYER_GRBG); }
};

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

// Whether robot i takes part in a motion event within [t0, t1].
bool disturbed(const MotionTrace& m, int i, double t0, double t1) {
  return std::any_of(m.events.begin(), m.events.end(), [&](const MotionEvent& e) {
    return (e.a == i || e.b == i) && e.time_s >= t0 && e.time_s <= t1;
  });
}

// Segments p0-p1 and q0-q1 cross (proper intersection).
bool segments_cross(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
  auto side = [](double px, double py, double qx, double qy, double rx, double ry) {
    return (qx - px) * (ry - py) - (qy - py) * (rx - px);
  };
  const double d1 = side(cx, cy, dx, dy, ax, ay), d2 = side(cx, cy, dx, dy, bx, by);
  const double d3 = side(ax, ay, bx, by, cx, cy), d4 = side(ax, ay, bx, by, dx, dy);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

// The truth of every frame, read back from the files mrt-render's writer makes.
std::vector<mrt::tools::Truth> written_truths(const Sequence& seq, const mrt_test::ScratchDir& dir) {
  std::vector<mrt::tools::Truth> out;
  for (long f = 0; f < seq.spec.frames; ++f) {
    std::string err;
    const std::string path = dir.file(std::to_string(f) + ".json");
    REQUIRE(mrt::tools::write_truth(path, sequence_frame_truth(seq, f), err));
    mrt::tools::Truth t;
    REQUIRE(mrt::tools::read_truth(path, t, err));
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST_CASE("sequence truth: IDs stay, positions advance by velocity / fps, speeds and turns hold",
          "[render][sequence]") {
  const Seq16Like cfg;
  const Sequence seq = cfg.make();
  mrt_test::ScratchDir dir("seq-truth");
  const std::vector<mrt::tools::Truth> truths = written_truths(seq, dir);
  const SequenceSpec& s = cfg.spec;
  const double dt = 1 / s.fps, h = seq.motion.substep_s;
  const size_t n = truths[0].robots.size();
  REQUIRE(n == 12);

  std::set<int> ids;
  for (const auto& r : truths[0].robots) ids.insert(r.id);
  CHECK(ids.size() == n);  // unique

  // Second-order error of the trapezoid rule on a path whose acceleration
  // jumps when a segment changes mid-frame (turn and speed change at once),
  // plus the truth's rounding (1e-4 px positions, 1e-3 px/s velocities).
  const double jump = 2 * s.max_turn_rad_s * s.max_speed_px_s + 2 * s.max_accel_px_s2;
  const double step_bound = jump * dt * dt / 8 + s.max_speed_px_s * std::pow(s.max_turn_rad_s * dt, 2) +
                            2e-4 + 1e-3 * dt;
  const double v_min = s.min_speed_share * s.max_speed_px_s;
  long smooth_steps = 0, disturbed_steps = 0;
  double worst_step = 0;
  for (size_t f = 0; f < truths.size(); ++f) {
    const auto& t = truths[f];
    REQUIRE(t.fps.has_value());
    CHECK(*t.fps == s.fps);
    REQUIRE(t.robots.size() == n);
    for (size_t i = 0; i < n; ++i) {
      const auto& r = t.robots[i];
      INFO("frame " << f << " robot " << r.id);
      CHECK(r.id == truths[0].robots[i].id);  // same robot, same place in the list
      REQUIRE(r.vx.has_value());
      REQUIRE(r.visible.has_value());
      const double speed = std::hypot(*r.vx, *r.vy);
      CHECK(speed <= s.max_speed_px_s + 1e-2);
      // Heading = direction of travel (rounded to 1e-6 rad, velocity to 1e-3).
      CHECK(std::fabs(wrap(r.heading - std::atan2(*r.vy, *r.vx))) < 1e-5 + 2e-3 / speed);
      // Inside the walls.
      CHECK(r.x >= seq.arena.wall_margin - 1e-4);
      CHECK(r.x <= 767 - seq.arena.wall_margin + 1e-4);
      if (f == 0) continue;
      const auto& p = truths[f - 1].robots[i];
      const double t0 = (f - 1) * dt - h, t1 = f * dt + h;
      if (disturbed(seq.motion, static_cast<int>(i), t0, t1)) {
        ++disturbed_steps;
        continue;
      }
      ++smooth_steps;
      CHECK(speed >= v_min - 1e-2);
      const double ex = p.x + 0.5 * (*p.vx + *r.vx) * dt, ey = p.y + 0.5 * (*p.vy + *r.vy) * dt;
      const double err = std::hypot(r.x - ex, r.y - ey);
      worst_step = std::max(worst_step, err);
      CHECK(err <= step_bound);
      // Turning no faster than omega allows (plus the rounding).
      CHECK(std::fabs(wrap(r.heading - p.heading)) <= s.max_turn_rad_s * dt + 1e-4);
      // Accelerating no faster than allowed.
      CHECK(std::fabs(speed - std::hypot(*p.vx, *p.vy)) <= s.max_accel_px_s2 * dt + 1e-2);
    }
  }
  INFO("worst step error " << worst_step << " px, bound " << step_bound);
  CHECK(smooth_steps > 250);     // most of 29 x 12
  CHECK(disturbed_steps > 0);    // and some bounces
  CHECK(worst_step < step_bound);
}

TEST_CASE("sequence truth: never closer than 2 R, touching pairs, bounces, seam and path crossings",
          "[render][sequence]") {
  const Seq16Like cfg;
  const Sequence seq = cfg.make();
  const double R = cfg.layout.radius_px;
  const auto& frames = seq.motion.frames;
  const size_t n = frames[0].size();
  double closest = 1e9;
  long touching_frames = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const mrt::tools::Truth t = sequence_frame_truth(seq, static_cast<long>(f));
    bool touching = false;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < i; ++j) {
        const double d = std::hypot(t.robots[i].x - t.robots[j].x, t.robots[i].y - t.robots[j].y);
        closest = std::min(closest, d);
        touching = touching || d <= 2.1 * R + 1e-3;
      }
    touching_frames += touching;
    // Every convoy drives touching, 2.0..2.1 R apart, at one velocity.
    for (const auto& [a, b] : seq.motion.convoys[f]) {
      const RobotState &p = frames[f][a], &q = frames[f][b];
      const double d = std::hypot(p.x - q.x, p.y - q.y);
      CHECK(d >= 2 * R - 1e-6);
      CHECK(d <= 2.1 * R + 1e-6);
    }
  }
  INFO("closest " << closest << " px");
  CHECK(closest >= 2 * R - 1e-3);
  // The two pairs asked for start in convoy.
  CHECK(seq.motion.convoys[0].size() == 2);
  CHECK(touching_frames >= 10);

  long walls = 0, robots = 0;
  for (const MotionEvent& e : seq.motion.events) {
    walls += e.kind == MotionEvent::WallBounce;
    robots += e.kind == MotionEvent::RobotBounce || e.kind == MotionEvent::ConvoyFormed;
  }
  CHECK(walls > 0);

  // Robots cross camera seams (those put on one head across it).
  long seam_crossings = 0;
  for (size_t f = 1; f < frames.size(); ++f)
    for (size_t i = 0; i < n; ++i)
      seam_crossings += camera_at(768, 768, frames[f][i].x, frames[f][i].y) !=
                        camera_at(768, 768, frames[f - 1][i].x, frames[f - 1][i].y);
  INFO("seam crossings " << seam_crossings << ", robot contacts " << robots);
  CHECK(seam_crossings >= 2);
}

TEST_CASE("sequence faults: hidden and misprinted markers where the plan says, truth keeps the ID",
          "[render][sequence]") {
  Seq16Like cfg;
  const Sequence plain = cfg.make();
  const int target = plain.robots[3].color == MRT_COLOR_BLUE ? plain.robots[3].id + 64 : plain.robots[3].id;
  cfg.spec.hidden_spans = {{target, 10, 18}};  // 0.3 s at 30 fps
  const Sequence seq = cfg.make();
  const long slots = cfg.spec.frames * cfg.layout.robots;
  CHECK(seq.faults.hidden_slots == 9 + std::lround(cfg.spec.hide_fraction * slots));
  CHECK(seq.faults.misprinted_slots == std::lround(cfg.spec.misprint_fraction * slots));

  std::set<int> worn;
  for (const RobotSpec& r : seq.robots) worn.insert(r.id);
  long hidden_seen = 0, misprints_seen = 0;
  for (long f = 0; f < cfg.spec.frames; ++f) {
    const mrt::tools::Truth t = sequence_frame_truth(seq, f);
    const SceneSpec scene = sequence_frame_scene(seq, f);
    size_t shown = 0;
    for (size_t i = 0; i < t.robots.size(); ++i) {
      INFO("frame " << f << " robot " << t.robots[i].id);
      const bool hidden = seq.faults.hidden[f][i];
      CHECK(*t.robots[i].visible == !hidden);
      if (t.robots[i].id == target && f >= 10 && f <= 18) CHECK(hidden);
      hidden_seen += hidden;
      CHECK(t.robots[i].id == (seq.robots[i].color == MRT_COLOR_BLUE ? 64 : 0) + seq.robots[i].id);
      if (hidden) continue;
      // Shown robots are drawn, in order, with their printed code.
      REQUIRE(shown < scene.robots.size());
      const RobotSpec& drawn = scene.robots[shown++];
      CHECK(drawn.id == seq.robots[i].id);
      const int printed = seq.faults.printed_id[f][i];
      CHECK(drawn.printed_id == printed);
      if (printed >= 0) {
        ++misprints_seen;
        const int diff = printed ^ drawn.id;
        CHECK(diff != 0);
        CHECK((diff & (diff - 1)) == 0);  // one cell
        CHECK(worn.count(printed) == 0);  // 12 robots leave codes nobody wears
      }
      // Motion blur along the velocity: travel = v * exposure.
      const RobotState& st = seq.motion.frames[f][i];
      CHECK(drawn.motion_x == Approx(st.vx * cfg.spec.exposure_ms / 1000));
      CHECK(drawn.motion_y == Approx(st.vy * cfg.spec.exposure_ms / 1000));
    }
    CHECK(shown == scene.robots.size());
  }
  CHECK(hidden_seen == seq.faults.hidden_slots);
  CHECK(misprints_seen == seq.faults.misprinted_slots);
}

TEST_CASE("sequence frames: a hidden marker leaves floor, a shown one its ring; floor stays, noise moves",
          "[render][sequence]") {
  Seq16Like cfg;
  cfg.spec.frames = 3;
  cfg.spec.hide_fraction = 0.2;  // 7 of 36
  const Sequence seq = cfg.make();
  std::vector<RenderedFrame> images;
  for (long f = 0; f < 3; ++f) images.push_back(render_scene(sequence_frame_scene(seq, f)));
  // The ring's red at 0.92 R: high on R sites, low on G sites, where drawn.
  long hidden_checked = 0;
  for (long f = 0; f < 3; ++f) {
    const mrt::tools::Truth t = sequence_frame_truth(seq, f);
    for (size_t i = 0; i < t.robots.size(); ++i) {
      const auto& r = t.robots[i];
      long red = 0, probes = 0;
      for (int k = 0; k < 64; ++k) {
        const double a = 2 * M_PI * k / 64;
        const int x = static_cast<int>(std::lround(r.x + 0.92 * 13 * std::cos(a)));
        const int y = static_cast<int>(std::lround(r.y + 0.92 * 13 * std::sin(a)));
        if (bayer_channel(MRT_BAYER_GRBG, x, y) != 0) continue;
        ++probes;
        red += images[f].mosaic[static_cast<size_t>(y) * 768 + x] > 150;
      }
      INFO("frame " << f << " robot " << r.id << " red " << red << " of " << probes);
      // Neighbours of touching pairs and distractors may lend a few.
      if (*r.visible) {
        CHECK(red >= probes * 3 / 4);
      } else {
        CHECK(red <= probes / 4);
        ++hidden_checked;
      }
    }
  }
  CHECK(hidden_checked == seq.faults.hidden_slots);
  // Floor far from every robot's path: equal up to the noise in every frame.
  double diff = 0;
  long count = 0;
  for (int y = 0; y < 768; y += 7)
    for (int x = 0; x < 768; x += 7) {
      bool clear = true;
      for (long f = 0; f < 3 && clear; ++f)
        for (const auto& st : seq.motion.frames[f]) clear = clear && std::hypot(st.x - x, st.y - y) > 40;
      if (!clear) continue;
      diff += images[1].mosaic[y * 768 + x] - images[0].mosaic[y * 768 + x];
      ++count;
    }
  CHECK(count > 1000);
  CHECK(std::fabs(diff / count) < 0.5);            // same floor and lighting
  CHECK(images[0].mosaic != images[1].mosaic);      // not the same noise
}

TEST_CASE("a 64-robot 2048² sequence of 300 frames keeps its guarantees; convoys form on the way",
          "[render][sequence]") {
  SequenceSpec spec;
  spec.frames = 300;
  spec.seed = 3;
  LayoutSpec layout;  // 2048², 64 robots, 30 % touching
  const Sequence seq = make_sequence(spec, layout, SceneSpec{}, MRT_BAYER_GRBG);
  const double R = layout.radius_px;
  double closest = 1e9;
  long touching_frames = 0;
  for (const auto& frame : seq.motion.frames) {
    bool touching = false;
    for (size_t i = 0; i < frame.size(); ++i)
      for (size_t j = 0; j < i; ++j) {
        const double d = std::hypot(frame[i].x - frame[j].x, frame[i].y - frame[j].y);
        closest = std::min(closest, d);
        touching = touching || d <= 2.1 * R;
      }
    touching_frames += touching;
  }
  long formed = 0;
  for (const MotionEvent& e : seq.motion.events) formed += e.kind == MotionEvent::ConvoyFormed;
  // Paths crossing (robots passing where another was), among the first 16
  // robots over the first 2 s: all pairs of frame steps.
  const auto& frames = seq.motion.frames;
  long path_crossings = 0;
  for (size_t i = 0; i < 16; ++i)
    for (size_t j = 0; j < i; ++j)
      for (size_t f = 1; f < 60; ++f)
        for (size_t g = 1; g < 60; ++g)
          path_crossings += segments_cross(frames[f - 1][i].x, frames[f - 1][i].y, frames[f][i].x, frames[f][i].y,
                                           frames[g - 1][j].x, frames[g - 1][j].y, frames[g][j].x, frames[g][j].y);
  INFO("closest " << closest << ", convoys formed " << formed << ", touching in " << touching_frames
                  << ", path crossings " << path_crossings);
  CHECK(path_crossings >= 3);
  CHECK(closest >= 2 * R - 1e-6);
  CHECK(seq.motion.convoys[0].size() == 9);  // floor(0.3 * 64 / 2)
  CHECK(formed >= 5);
  CHECK(touching_frames >= 250);
}

TEST_CASE("sequences are deterministic per seed", "[render][sequence]") {
  Seq16Like cfg;
  cfg.spec.frames = 5;
  const Sequence a = cfg.make(), b = cfg.make();
  cfg.spec.seed = 8;
  const Sequence c = cfg.make();
  CHECK(mrt::tools::format_truth(sequence_frame_truth(a, 4)) == mrt::tools::format_truth(sequence_frame_truth(b, 4)));
  CHECK(mrt::tools::format_truth(sequence_frame_truth(a, 4)) != mrt::tools::format_truth(sequence_frame_truth(c, 4)));
}

TEST_CASE("bad sequence specs fail with a message naming the field", "[render][sequence]") {
  struct Case {
    void (*change)(SequenceSpec&, LayoutSpec&);
    const char* expect;
  };
  const Case cases[] = {
      {[](SequenceSpec& s, LayoutSpec&) { s.fps = 0; }, "fps"},
      {[](SequenceSpec& s, LayoutSpec&) { s.frames = 0; }, "frames"},
      {[](SequenceSpec& s, LayoutSpec&) { s.max_speed_px_s = std::nan(""); }, "max speed"},
      {[](SequenceSpec& s, LayoutSpec&) { s.max_turn_rad_s = -1; }, "max turn"},
      {[](SequenceSpec& s, LayoutSpec&) { s.exposure_ms = 1000, s.max_speed_px_s = 1000; }, "exposure"},
      {[](SequenceSpec& s, LayoutSpec&) { s.hide_fraction = 1.5; }, "hide fraction"},
      {[](SequenceSpec& s, LayoutSpec&) { s.misprint_fraction = 0.6, s.hide_fraction = 0.6; }, "add up"},
      {[](SequenceSpec& s, LayoutSpec&) { s.hidden_spans = {{5, 3, 2}}; }, "hidden span"},
      {[](SequenceSpec& s, LayoutSpec&) { s.hidden_spans = {{5, 0, 30}}; }, "hidden span"},
      {[](SequenceSpec& s, LayoutSpec&) { s.hidden_spans = {{127, 0, 3}}; }, "no robot"},
      {[](SequenceSpec&, LayoutSpec& l) { l.distortion[2] = 0.05; }, "distortion"},
      {[](SequenceSpec&, LayoutSpec& l) { l.radius_scale[0] = 1.1; }, "radius scale"},
      {[](SequenceSpec&, LayoutSpec& l) { l.motion_blur_px = 3; }, "exposure"},
  };
  for (const Case& c : cases) {
    Seq16Like cfg;
    c.change(cfg.spec, cfg.layout);
    INFO(c.expect);
    try {
      cfg.make();
      FAIL("accepted");
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find(c.expect) != std::string::npos);
    }
  }
  // A layout the robots do not fit into is a runtime error, not a hang.
  Seq16Like crowded;
  crowded.layout.robots = 2000;
  CHECK_THROWS_AS(crowded.make(), std::runtime_error);
  // Frames outside the sequence.
  const Sequence seq = Seq16Like().make();
  CHECK_THROWS_AS(sequence_frame_truth(seq, 30), std::invalid_argument);
  CHECK_THROWS_AS(sequence_frame_scene(seq, -1), std::invalid_argument);
}

TEST_CASE("--hide-robot spans parse as ID:FROM:TO", "[render][sequence]") {
  HiddenSpan span;
  std::string err;
  REQUIRE(parse_hidden_span("17:10:18", span, err));
  CHECK(span.id == 17);
  CHECK(span.from == 10);
  CHECK(span.to == 18);
  for (const char* bad : {"", "17", "17:10", "17:10:", "a:1:2", "17:10:18:3", "17:18:10", "-1:0:2", "128:0:2",
                          "17:+1:2", "17: 1:2"}) {
    INFO(bad);
    CHECK_FALSE(parse_hidden_span(bad, span, err));
    CHECK(err.find("ID") != std::string::npos);
  }
}
