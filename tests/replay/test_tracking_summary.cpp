// The replay summary's counts (tracking_tally) and its likely-cause line
// (likely_cause), from hand-made frame results.
#include <catch2/catch.hpp>
#include <cmath>

#include "likely_cause.hpp"
#include "tracking_tally.hpp"

using namespace mrt::replay;

namespace {

mrt_params requested(float radius_px) {
  mrt_params p;
  mrt_params_default(&p);
  p.radius_px = radius_px;
  return p;
}

mrt_pose robot(int id, float heading = 0) { return {100, 100, heading, id, MRT_COLOR_RED, 0.9f, 13, NAN, NAN, NAN, -1, 0}; }

// A frame with `robots` found and `n` clusters rejected for `reason`, each
// fitted at radius_of(i).
template <class RadiusOf>
FrameResult frame(int robots, mrt_reject_reason reason, int n, RadiusOf radius_of, float tracked_px = 9) {
  FrameResult r;
  for (int i = 0; i < robots; ++i) r.poses.push_back(robot(i));
  r.info.radius_px = tracked_px;
  r.info.candidates = 100;
  r.info.rejected[reason] = static_cast<uint32_t>(n);
  for (int i = 0; i < n; ++i) r.rejections.push_back({10.0f * i, 50, radius_of(i), reason, MRT_COLOR_RED});
  return r;
}

FrameResult frame(int robots, mrt_reject_reason reason, int n) {
  return frame(robots, reason, n, [](int) { return 12.0f; });
}

}  // namespace

TEST_CASE("radius histogram quantiles", "[replay][summary]") {
  RadiusHistogram h;
  CHECK(h.quantile(0.5) == 0);
  h.add(0);             // no ring fitted: not a radius
  h.add(std::nanf(""));
  CHECK(h.count() == 0);
  for (int i = 1; i <= 100; ++i) h.add(10.0f + 0.1f * i);  // 10.1 .. 20.0
  CHECK(h.count() == 100);
  CHECK(h.quantile(0.0) == Approx(10.1).margin(0.05));
  CHECK(h.quantile(0.1) == Approx(11.1).margin(0.06));
  CHECK(h.quantile(0.5) == Approx(15.1).margin(0.06));
  CHECK(h.quantile(1.0) == Approx(20.0).margin(0.05));
  h.add(1e6f);  // absurd fits share the last bin instead of growing it
  CHECK(h.quantile(1.0) == Approx(2 * MRT_RADIUS_MAX_PX).margin(0.05));
}

TEST_CASE("the tally counts robots, unknowns and rejections, most frequent first", "[replay][summary]") {
  TrackingTally t;
  FrameResult a;
  a.poses = {robot(3), robot(MRT_ID_UNKNOWN), robot(MRT_ID_UNKNOWN, std::nanf(""))};
  a.info.radius_px = 13;
  a.info.rejected[MRT_REJECT_NO_RING] = 2;
  a.info.rejected[MRT_REJECT_DUPLICATE] = 5;
  t.add(a);
  FrameResult b;  // nothing found
  b.info.radius_px = 13;
  b.info.rejected[MRT_REJECT_NO_CONTRAST] = 2;
  t.add(b);
  CHECK(t.frames == 2);
  CHECK(t.frames_without_robots == 1);
  CHECK(t.robots == 3);
  CHECK(t.unknown_ids == 2);
  CHECK(t.unknown_headings == 1);
  CHECK(t.rejected_total() == 9);
  CHECK(t.tracked_radius_px == 13.0f);
  CHECK(format_tally(t) ==
        "robots: 3 found in 2 frames (1 without robots), 2 with unknown ID, 1 with unknown heading\n"
        "rejected clusters: 5 duplicate, 2 no ring, 2 no contrast\n");

  // IDs lost to another robot's read are named among the unknown.
  FrameResult c;
  c.poses = {robot(MRT_ID_UNKNOWN), robot(MRT_ID_UNKNOWN)};
  c.info.radius_px = 13;
  c.info.id_conflicts = 2;
  t.add(c);
  CHECK_THAT(format_tally(t), Catch::StartsWith("robots: 5 found in 3 frames (1 without robots), 4 with unknown ID "
                                                "(2 read as another robot's), 1 with unknown heading\n"));

  TrackingTally clean;
  clean.add(frame(4, MRT_REJECT_NO_RING, 0));
  CHECK_THAT(format_tally(clean), Catch::EndsWith("rejected clusters: none\n"));
}

TEST_CASE("no cause line when the frames are fine", "[replay][summary]") {
  TrackingTally t;
  for (int i = 0; i < 4; ++i) t.add(frame(16, MRT_REJECT_NO_RING, 30));  // clutter, robots found
  t.add(frame(0, MRT_REJECT_RING_BROKEN, 2));                             // one empty frame of five
  CHECK(likely_cause(t, requested(13)) == "");
  CHECK(likely_cause(TrackingTally{}, requested(13)) == "");
}

TEST_CASE("rings rejected for their radius: the range and a radius to try", "[replay][summary]") {
  // Rings of 12.61 .. 13.41 px tracked with --radius 9 (range 6.12 .. 11.25);
  // the middle 80 % of them run 12.66 .. 13.36.
  TrackingTally t;
  for (int f = 0; f < 3; ++f)
    t.add(frame(0, MRT_REJECT_RADIUS, 17, [](int i) { return 12.61f + 0.05f * i; }));
  CHECK(likely_cause(t, requested(9)) ==
        "most rings were rejected as \"radius out of range\": fitted radii 12.7..13.4 px (median 13.0) "
        "against the range 6.1..11.2 px from --radius 9: try --radius 13");

  // All alike: one value. A given range is named, and spelt out in the hint.
  TrackingTally same;
  same.add(frame(0, MRT_REJECT_RADIUS, 10, [](int) { return 15.3f; }, 13));
  mrt_params p = requested(13);
  p.radius_max_px = 14;
  CHECK(likely_cause(same, p) ==
        "most rings were rejected as \"radius out of range\": fitted radii 15.3 px against the range 8.8..14.0 px "
        "from --radius 13 --radius-max 14: try --radius 15 --radius-min 10 --radius-max 19");
}

TEST_CASE("radii too spread for one radius's range get a range of their own", "[replay][summary]") {
  // Near and far cameras: rings of 10 .. 20 px, the middle 80 % 11.01 ..
  // 19.01, tracked with an estimate.
  TrackingTally t;
  t.add(frame(0, MRT_REJECT_RADIUS, 101, [](int i) { return 10.01f + 0.1f * i; }, 30));
  const std::string cause = likely_cause(t, requested(0));
  CHECK_THAT(cause, Catch::Contains("fitted radii 11.0..19.0 px (median 15.0)"));
  CHECK_THAT(cause, Catch::Contains("against the range 20.4..37.5 px from --radius 0 (estimated 30.0)"));
  CHECK_THAT(cause, Catch::EndsWith("try --radius 15 --radius-min 10 --radius-max 20"));
}

TEST_CASE("a small radius on the downscaled frame asks for --no-downscale", "[replay][summary]") {
  TrackingTally t;
  t.add(frame(0, MRT_REJECT_RADIUS, 10, [](int) { return 6.0f; }, 13));
  CHECK_THAT(likely_cause(t, requested(13)), Catch::EndsWith("try --radius 6 --no-downscale"));
  mrt_params full = requested(13);
  full.downscale = 0;
  CHECK_THAT(likely_cause(t, full), Catch::EndsWith("try --radius 6"));
}

TEST_CASE("no candidates at all: the Bayer pattern and colours", "[replay][summary]") {
  TrackingTally t;
  for (int i = 0; i < 4; ++i) {
    FrameResult r;
    r.info.radius_px = 13;
    t.add(r);
  }
  mrt_params p = requested(13);
  p.bayer = MRT_BAYER_RGGB;
  CHECK(likely_cause(t, p) ==
        "no ring-coloured circles were found: check --bayer (RGGB here), --colors and the exposure");

  TrackingTally clutter;  // ring-coloured spots, but no ring around any
  clutter.add(frame(0, MRT_REJECT_NO_RING, 7));
  CHECK(likely_cause(clutter, requested(13)) ==
        "7 clusters of the ring colour, but no ring edge around them: check --bayer (GRBG here), --colors and "
        "the exposure");
}

TEST_CASE("out of focus or occluded markers", "[replay][summary]") {
  TrackingTally t;
  t.add(frame(2, MRT_REJECT_NO_CONTRAST, 30));
  t.add(frame(1, MRT_REJECT_RING_BROKEN, 10));
  t.add(frame(0, MRT_REJECT_NO_RING, 50));  // clutter does not outvote them
  CHECK(likely_cause(t, requested(13)) ==
        "most rings were rejected as \"no contrast\" (30 of 40): the markers look out of focus or occluded: "
        "check the focus and what covers them");
}

TEST_CASE("--radius 0 that never found a ring to measure", "[replay][summary]") {
  TrackingTally t;
  for (int i = 0; i < 3; ++i) {
    FrameResult r;
    r.info.flags = MRT_FLAG_RADIUS_UNKNOWN;
    t.add(r);
  }
  CHECK(likely_cause(t, requested(0)) ==
        "--radius 0 found no rings to estimate the radius from in 3 of 3 frames: check --bayer (GRBG here), "
        "--colors and the exposure, or give --radius");
}
