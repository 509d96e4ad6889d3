// mrt-live's parts that need no camera: the command line, frame matching and
// the threads that keep the cores awake.
#include <catch2/catch.hpp>

#include <sched.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "camera_limits.hpp"
#include "core_keep_awake.hpp"
#include "frame_matcher.hpp"
#include "live_options.hpp"

using namespace mrt::live;

TEST_CASE("live options: defaults, layouts and camera settings", "[live]") {
  ParseResult r = parse_live_options({"10.0.0.1", "10.0.0.2", "10.0.0.3", "10.0.0.4"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.columns == 2);
  CHECK(r.options.rows == 2);
  CHECK(r.options.tracker.params.bayer == MRT_BAYER_GRBG);
  CHECK(r.options.camera.packet_resend);
  CHECK(r.options.keep_awake < 0);  // one spinning thread per CPU

  r = parse_live_options({"--pixel-format", "BayerRG8", "--frequency=30", "--packet-size", "8192",
                          "--gv-packet-resend", "never", "--radius", "9", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.columns == 1);  // one camera is the whole arena
  CHECK(r.options.tracker.params.bayer == MRT_BAYER_RGGB);
  CHECK(r.options.tracker.params.radius_px == 9.0f);
  CHECK(r.options.camera.frequency == 30.0);
  CHECK(r.options.camera.packet_size == 8192);
  CHECK_FALSE(r.options.camera.packet_resend);

  // The radius range, and 0 = estimate, as in mrt-replay.
  r = parse_live_options({"--radius", "0", "--radius-min", "10", "--radius-max=20", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.tracker.params.radius_px == 0.0f);
  CHECK(r.options.tracker.params.radius_min_px == 10.0f);
  CHECK(r.options.tracker.params.radius_max_px == 20.0f);

  r = parse_live_options({"--pixel-format", "BayerRG8", "--bayer", "BGGR", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.tracker.params.bayer == MRT_BAYER_BGGR);  // an explicit --bayer wins

  CHECK_FALSE(r.options.track);
  r = parse_live_options({"--track", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.track);
  mrt_filter_params d;
  mrt_filter_params_default(&d);
  CHECK(r.options.filter.coast_s == d.coast_s);
#if MRT_LIVE_PUBLISH
  r = parse_live_options({"--track", "--publish-tracked", ":10012", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  REQUIRE(r.options.publish.tracked_target);
  CHECK(r.options.publish.tracked_target->address == "224.5.23.2");
  CHECK(r.options.publish.tracked_target->port == 10012);
  r = parse_live_options({"--track", "--publish-tracked", "10.0.0.9", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.publish.tracked_target->port == 10010);  // the tracked format's port
  r = parse_live_options({"--publish-tracked", "10.0.0.9", "cam"});
  CHECK(r.outcome == ParseOutcome::kError);
  CHECK_THAT(r.error, Catch::Contains("--publish-tracked needs --track"));
#endif

  r = parse_live_options({"--layout", "3x1", "a", "b", "c"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.columns == 3);
}

TEST_CASE("live options: bad command lines are refused with the reason", "[live]") {
  auto error_of = [](const std::vector<std::string>& a) {
    ParseResult r = parse_live_options(a);
    REQUIRE(r.outcome == ParseOutcome::kError);
    return r.error;
  };
  CHECK(error_of({}) == "no CAMERA given");
  CHECK_THAT(error_of({"--layout", "2x2", "a", "b"}), Catch::Contains("needs 4 cameras, got 2"));
  CHECK_THAT(error_of({"--pixel-format", "Mono8", "a"}), Catch::Contains("BayerGR8"));
  CHECK_THAT(error_of({"--width", "641", "a"}), Catch::Contains("even"));
  CHECK_THAT(error_of({"--frequency", "0", "a"}), Catch::Contains("frames/s"));
  CHECK_THAT(error_of({"--frequency", "30", "--trigger", "Line1", "a"}),
             Catch::Contains("exclude"));
  CHECK_THAT(error_of({"--radius", "x", "a"}), Catch::Contains("--radius 'x'"));
  CHECK_THAT(error_of({"--radius-min", "2", "a"}), Catch::Contains("--radius-min '2'"));
  CHECK_THAT(error_of({"--radius-min", "20", "--radius-max", "15", "a"}),
             Catch::Contains("--radius-min 20 is above --radius-max 15"));
  CHECK_THAT(error_of({"--bogus", "a"}), Catch::Contains("unknown option '--bogus'"));
  CHECK_THAT(error_of({"a", "a"}), Catch::Contains("given twice"));
  CHECK_THAT(error_of({"--publish", "nowhere:1", "a"}), Catch::Contains("IPv4"));
  CHECK_THAT(error_of({"--publish", "127.0.0.1:99999", "a"}), Catch::Contains("port"));
  CHECK_THAT(error_of({"--duration"}), Catch::Contains("needs a value"));
}

TEST_CASE("live options: --help names every camera setting", "[live]") {
  const std::string h = live_help_text();
  for (const char* o : {"--pixel-format", "--frequency", "--trigger", "--exposure", "--gain",
                        "--packet-size", "--gv-packet-delay", "--gv-socket-buffer-size",
                        "--gv-packet-resend", "--record", "--publish", "--duration", "--layout",
                        "--radius-min", "--radius-max"})
    CHECK_THAT(h, Catch::Contains(o));
}

namespace {
Candidate at(int slot, uint64_t ms, int64_t arrival_ms = 1000) {
  return {slot, ms * 1000000, arrival_ms * 1000000, static_cast<uint64_t>(slot + 1)};
}
constexpr int64_t kNow = 1000 * 1000000LL, kStale = 300 * 1000000LL;
}  // namespace

TEST_CASE("frame matcher: the laggard's newest frame and the others' nearest", "[live]") {
  // Camera 1 lags: its newest (200 ms) is the reference; the others give
  // their frames nearest to 200 ms.
  std::vector<std::vector<Candidate>> l = {{at(0, 166), at(1, 200), at(2, 233)},
                                           {at(0, 133), at(1, 201)},
                                           {at(0, 199), at(1, 232)}};
  auto m = match_frames(l, 10 * 1000000, {}, kNow, kStale);
  REQUIRE(m);
  CHECK(m->reference_ns == 201 * 1000000ULL);
  CHECK(m->picks[0].slot == 1);
  CHECK(m->picks[1].slot == 1);
  CHECK(m->picks[2].slot == 0);
  // The same frames again: no second arena frame of them.
  CHECK_FALSE(match_frames(l, 10 * 1000000, {200 * 1000000ULL, 201 * 1000000ULL, 199 * 1000000ULL},
                           kNow, kStale));
  // Camera 0's 233 ms frame has come, but the laggard's newest (camera 2,
  // 199 ms) was used already: still nothing new.
  CHECK_FALSE(match_frames({{at(0, 200), at(2, 233)}, {at(1, 201)}, {at(0, 199)}}, 10 * 1000000,
                           {200 * 1000000ULL, 201 * 1000000ULL, 199 * 1000000ULL}, kNow, kStale));
  // Once every camera has a newer frame, the next arena frame is made.
  m = match_frames({{at(2, 233)}, {at(1, 234)}, {at(1, 232)}}, 10 * 1000000,
                   {200 * 1000000ULL, 201 * 1000000ULL, 199 * 1000000ULL}, kNow, kStale);
  REQUIRE(m);
  CHECK(m->reference_ns == 232 * 1000000ULL);
}

TEST_CASE("frame matcher: out of tolerance waits, a stale camera is left out", "[live]") {
  std::vector<std::vector<Candidate>> l = {{at(0, 200)}, {at(0, 230)}};
  CHECK_FALSE(match_frames(l, 10 * 1000000, {}, kNow, kStale));
  // Camera 1's newest arrived 500 ms ago: left out (black tile), camera 0 goes on.
  l = {{at(0, 200)}, {at(0, 230, 500)}, {}};
  auto m = match_frames(l, 10 * 1000000, {}, kNow, kStale);
  REQUIRE(m);
  CHECK(m->picks[0].slot == 0);
  CHECK(m->picks[1].slot == -1);
  CHECK(m->picks[2].slot == -1);
  CHECK_FALSE(match_frames({{}, {}}, 10 * 1000000, {}, kNow, kStale));
}

TEST_CASE("frame matcher: a camera that missed a frame is left out once its next one is late", "[live]") {
  // Round 200 was used; round 233 came from cameras 0 and 1, camera 2 let
  // its trigger pass (its newest is round 200's, used), or stalled.
  const std::vector<uint64_t> used = {200 * 1000000ULL, 201 * 1000000ULL, 199 * 1000000ULL};
  constexpr int64_t late_after_50_ms = 50 * 1000000LL;
  auto frames = [](int64_t camera2_arrival_ms) {
    return std::vector<std::vector<Candidate>>{{at(0, 200, 940), at(1, 233, 975)},
                                               {at(0, 201, 941), at(1, 234, 976)},
                                               {at(0, 199, camera2_arrival_ms)}};
  };
  // Without the rule (or before camera 2's next frame is late: its newest
  // arrived 40 ms ago), camera 2's frame may still come.
  CHECK_FALSE(match_frames(frames(940), 10 * 1000000, used, kNow, kStale));
  int64_t retry_at = -1;
  CHECK_FALSE(match_frames(frames(960), 10 * 1000000, used, kNow, kStale, late_after_50_ms, &retry_at));
  CHECK(retry_at == (960 + 50) * 1000000LL);  // when it will be late, which no arrival signals
  // Late: the arena frame is made without camera 2 (a black tile).
  auto m = match_frames(frames(940), 10 * 1000000, used, kNow, kStale, late_after_50_ms, &retry_at);
  REQUIRE(m);
  CHECK(retry_at == 0);
  CHECK(m->reference_ns == 233 * 1000000ULL);
  CHECK(m->picks[0].slot == 1);
  CHECK(m->picks[1].slot == 1);
  CHECK(m->picks[2].slot == -1);
  // Camera 2's frame of that moment comes after all: it is of the moment
  // the others gave already, so it makes no arena frame of its own.
  const std::vector<uint64_t> after = {233 * 1000000ULL, 234 * 1000000ULL, 199 * 1000000ULL};
  CHECK_FALSE(match_frames({{at(1, 233, 975)}, {at(1, 234, 976)}, {at(0, 199, 940), at(1, 232, 995)}}, 10 * 1000000,
                           after, kNow, kStale, late_after_50_ms));
  // Camera 2's frame before the one it missed made no arena frame either
  // (never used): it is still of an earlier moment, left out.
  m = match_frames(frames(940), 10 * 1000000, {200 * 1000000ULL, 201 * 1000000ULL, 166 * 1000000ULL}, kNow,
                   kStale, late_after_50_ms);
  REQUIRE(m);
  CHECK(m->picks[2].slot == -1);
  // Free-running cameras out of phase: the laggard's newest frame is the
  // reference as ever, nobody is left out.
  m = match_frames({{at(0, 200, 990)}, {at(0, 203, 993)}, {at(0, 185, 985)}}, 20 * 1000000, {}, kNow, kStale,
                   late_after_50_ms);
  REQUIRE(m);
  CHECK(m->picks[2].slot == 0);
  // The next round from every camera is matched as ever.
  m = match_frames({{at(0, 266)}, {at(0, 267)}, {at(1, 232), at(0, 265)}}, 10 * 1000000, after, kNow, kStale,
                   late_after_50_ms);
  REQUIRE(m);
  CHECK(m->reference_ns == 265 * 1000000ULL);
  CHECK(m->picks[2].slot == 0);
}

TEST_CASE("live options: arv-camera-test's names, -h, triggers and an empty --publish", "[live]") {
  CHECK(parse_live_options({"-h"}).outcome == ParseOutcome::kHelp);
  ParseResult r = parse_live_options({"--gv-packet-size", "9000", "--no-packet-resend", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.camera.packet_size == 9000);
  CHECK_FALSE(r.options.camera.packet_resend);
  // The old names stay as aliases.
  r = parse_live_options({"--packet-size", "8192", "--gv-packet-resend", "never", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.camera.packet_size == 8192);
  CHECK_FALSE(r.options.camera.packet_resend);

  r = parse_live_options({"--trigger", "Software", "--frequency", "30", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.camera.trigger == CameraSettings::Trigger::kSoftware);
  CHECK(r.options.camera.frequency == 30.0);
  r = parse_live_options({"--trigger", "line1", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  CHECK(r.options.camera.trigger == CameraSettings::Trigger::kHardware);
  CHECK(r.options.camera.trigger_source == "line1");
  CHECK(r.options.match_clock == LiveOptions::MatchClock::kAuto);

  auto error_of = [](const std::vector<std::string>& a) {
    ParseResult e = parse_live_options(a);
    REQUIRE(e.outcome == ParseOutcome::kError);
    return e.error;
  };
  CHECK_THAT(error_of({"--trigger", "software", "cam"}), Catch::Contains("needs --frequency"));
  CHECK_THAT(error_of({"--trigger", "line1", "--frequency", "30", "cam"}),
             Catch::Contains("exclude each other"));
  CHECK_THAT(error_of({"--match-clock", "ptp", "cam"}), Catch::Contains("'auto', 'host' or 'camera'"));
#if MRT_LIVE_PUBLISH
  CHECK_THAT(error_of({"--publish", "", "cam"}), Catch::Contains("--publish '': expects"));
  CHECK_THAT(error_of({"--publish=", "cam"}), Catch::Contains("not an empty text"));
#endif
  const std::string h = live_help_text();
  for (const char* o : {"--gv-packet-size", "--no-packet-resend", "--trigger software", "-h,"})
    CHECK_THAT(h, Catch::Contains(o));
}

TEST_CASE("camera limits: each value out of range names itself and the range", "[live]") {
  CameraLimits l;
  l.sensor_width = l.sensor_height = 2048;
  l.width = l.height = {true, 1, 2048};
  l.x_offset = l.y_offset = {true, 0, 2048};
  l.frame_rate = {true, 0.1, 1000};
  l.exposure_us = {true, 10, 1e7};
  l.gain = {true, 0, 10};
  l.packet_size = {true, 220, 16404};
  CameraSettings s;
  CHECK(check_settings(s, l).empty());  // nothing given: nothing to refuse
  s.width = 2048;
  s.frequency = 1000;
  s.packet_size = 16404;
  CHECK(check_settings(s, l).empty());  // the ends of the ranges are in them
  s = CameraSettings{};
  s.width = 1024;
  s.x_offset = 1024;
  CHECK(check_settings(s, l).empty());
  s.x_offset = 1026;
  CHECK(check_settings(s, l) == "--x-offset 1026 + --width 1024 reach past the sensor's 2048 columns");
  s = CameraSettings{};
  s.frequency = 5000;
  CHECK(check_settings(s, l) == "--frequency 5000 is outside the camera's 0.1..1000");
  s = CameraSettings{};
  s.gain = 2;
  l.gain.known = false;
  CHECK(check_settings(s, l) == "--gain 2: the camera has no gain");
}

TEST_CASE("frame matcher: the tolerance follows the period the cameras reach", "[live]") {
  // Asked for 1000 frames/s (1 ms) but measured at 9 ms: the measured one
  // counts, or unsynchronised cameras never agree within 0.5 ms.
  MatchTiming t = match_timing({0.009, 0.0091}, {0.001, 0.001}, -1);
  CHECK(t.period_s == Approx(0.0091));
  CHECK(t.tolerance_ns == static_cast<uint64_t>(0.6 * 0.0091 * 1e9));
  CHECK(t.stale_ns == 250000000);  // never sooner than 0.25 s
  // Not measured yet: the rate the camera was set to; nothing known: 15 ms.
  t = match_timing({0, 0}, {0.1, 0}, -1);
  CHECK(t.tolerance_ns == 60000000);
  CHECK(t.stale_ns == 1000000000);
  CHECK(t.late_camera_ns == 150000000);  // a camera's next frame half a period overdue
  CHECK(match_timing({0}, {0}, -1).tolerance_ns == 15000000);
  CHECK(match_timing({0}, {0}, -1).late_camera_ns == 0);  // no period, no camera left out as late
  CHECK(match_timing({0.009}, {0}, 2.5).tolerance_ns == 2500000);  // --tolerance wins
  // Every camera lost: no fresh frame, the arena goes black.
  CHECK_FALSE(any_fresh_camera({{}, {at(0, 200, 500)}}, kNow, kStale));
  CHECK(any_fresh_camera({{}, {at(0, 200, 900)}}, kNow, kStale));
}

TEST_CASE("frame period: a lost frame the IDs do not show cannot double it", "[live]") {
  const uint64_t p = 100000000;  // 10 fps
  // Too few intervals: not measured (the nominal rate or 15 ms stands in).
  CHECK(period_from_intervals({p, p, p}, 4) == 0);
  // The start-up case seen with 2 % of packets lost: one of the first four
  // intervals spans two frames. Its median was 2p, so the matcher's
  // tolerance (0.6 of it) joined tiles a whole period apart.
  const double start_up = period_from_intervals({p + 1000000, 2 * p, p - 2000000, 2 * p}, 4);
  CHECK(start_up >= 0.098);  // one of the single-period intervals
  CHECK(start_up <= 0.101);
  // Host jitter of a few ms: the low quartile stays within it of the period.
  std::vector<uint64_t> jittered;
  for (int i = 0; i < 15; ++i) jittered.push_back(p + static_cast<uint64_t>((i * 7919) % 5) * 1000000);
  CHECK(period_from_intervals(jittered, 4) >= 0.1);
  CHECK(period_from_intervals(jittered, 4) <= 0.102);
  // Up to 11 of 15 doubled intervals leave it at the period.
  std::vector<uint64_t> mostly_doubled(11, 2 * p);
  mostly_doubled.insert(mostly_doubled.end(), 4, p);
  CHECK(period_from_intervals(mostly_doubled, 4) == Approx(0.1));
}

TEST_CASE("frame matcher: a camera's used frame is never the partner, its next one is", "[live]") {
  // Camera 0 ticks half a period out of phase with camera 1: its frame
  // nearest camera 1's 128 ms is the 100 ms one the last arena frame took;
  // the next, 160 ms, is within the tolerance and makes the arena frame
  // (before, the matcher gave up and both cameras lost a frame).
  auto m = match_frames({{at(0, 100), at(1, 160)}, {at(0, 128)}}, 40 * 1000000,
                        {100 * 1000000ULL, 95 * 1000000ULL}, kNow, kStale);
  REQUIRE(m);
  CHECK(m->picks[0].slot == 1);
  CHECK(m->reference_ns == 128 * 1000000ULL);
}

TEST_CASE("live options: every number's range is checked, printed in the error and in --help", "[live]") {
  struct Case {
    const char* option;
    const char* lowest;
    const char* below;
    const char* highest;
    const char* above;
    const char* range;
  } cases[] = {
      {"--width", "2", "1", "65536", "65537", "2..65536"},
      {"--height", "2", "0", "65536", "65538", "2..65536"},
      {"--x-offset", "0", "-2", "65536", "65538", "0..65536"},
      {"--y-offset", "0", "-2", "65536", "65538", "0..65536"},
      {"--frequency", "0.1", "0.09", "10000", "10000.5", "0.1..10000"},
      {"--exposure", "1", "0.5", "100000000", "1e9", "1..100000000"},
      {"--gain", "0", "-1", "1000", "1001", "0..1000"},
      {"--gv-packet-size", "576", "575", "65535", "65536", "576..65535"},
      {"--packet-size", "576", "575", "65535", "65536", "576..65535"},
      {"--gv-packet-delay", "0", "-1", "1000000000", "1000000001", "0..1000000000"},
      {"--gv-socket-buffer-size", "65536", "65535", "1073741824", "1073741825", "65536..1073741824"},
      {"--buffers", "4", "3", "1024", "1025", "4..1024"},
      {"--tolerance", "0", "-0.1", "10000", "10001", "0..10000"},
      {"--lost-after", "0.1", "0.05", "3600", "3601", "0.1..3600"},
      {"--duration", "0.1", "0", "10000000", "1e8", "0.1..10000000"},
      {"--sobel-threshold", "1", "0", "255", "256", "1..255"},
      {"--threads", "0", "-1", "256", "257", "0..256"},
      {"--keep-awake", "0", "-1", "1024", "1025", "0..1024"},
  };
  const std::string h = live_help_text();
  for (const Case& c : cases) {
    INFO(c.option);
    for (const char* fine : {c.lowest, c.highest}) {
      // --frequency needs no trigger; the ends of each range are in it.
      ParseResult r = parse_live_options({c.option, fine, "cam"});
      CHECK(r.outcome == ParseOutcome::kRun);
    }
    for (const char* bad : {c.below, c.above}) {
      ParseResult r = parse_live_options({c.option, bad, "cam"});
      REQUIRE(r.outcome == ParseOutcome::kError);
      CHECK_THAT(r.error, Catch::StartsWith(std::string(c.option) + " '" + bad + "': expects") &&
                              Catch::Contains(c.range));
    }
    CHECK_THAT(h, Catch::Contains(c.range));
  }
  // One line per option and none wider than a terminal.
  std::istringstream lines(h);
  for (std::string line; std::getline(lines, line);) {
    INFO(line);
    CHECK(line.size() <= 80);
  }
}

TEST_CASE("live options: the tracker options are mrt-replay's, white balance included", "[live]") {
  ParseResult r = parse_live_options({"--no-white-balance", "--white-balance-grid", "3x1", "--colors", "red,blue",
                                      "--detector", "cht", "--votes", "32", "--no-downscale", "--repeated-ids",
                                      "--device", "pocl", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kRun);
  const mrt_params& p = r.options.tracker.params;
  CHECK(p.white_balance == 0);
  CHECK(p.white_balance_cols == 3);
  CHECK(p.num_colors == 2);
  CHECK(p.detector == MRT_DETECTOR_CHT);
  CHECK(p.votes == 32);
  CHECK(p.downscale == 0);
  CHECK(p.unique_ids == 0);
  CHECK(r.options.tracker.device == "pocl");
  CHECK_FALSE(r.options.tracker.bayer_given);
  r = parse_live_options({"--votes", "24", "cam"});
  REQUIRE(r.outcome == ParseOutcome::kError);
  CHECK(r.error == "--votes '24': expects 16 or 32");
  CHECK(parse_live_options({"--version", "cam"}).outcome == ParseOutcome::kVersion);
  CHECK(parse_live_options({"--", "-odd-name"}).options.cameras == std::vector<std::string>{"-odd-name"});
}

namespace {

// The scheduling policy of each of this process's threads (field 41 of
// /proc/self/task/TID/stat).
std::vector<int> thread_policies() {
  std::vector<int> out;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream f(task.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    // The name (field 2) may hold spaces: count fields after its ')'.
    std::istringstream rest(stat.substr(stat.rfind(')') + 2));
    std::string field;
    for (int i = 3; i <= 41 && rest >> field; ++i)
      if (i == 41) out.push_back(std::stoi(field));
  }
  return out;
}

int threads_with_policy(int policy) {
  int n = 0;
  for (int p : thread_policies()) n += p == policy;
  return n;
}

}  // namespace

TEST_CASE("keep awake: one idle-priority thread per CPU asked for, gone with it", "[live]") {
  const int before = threads_with_policy(SCHED_IDLE);
  {
    const mrt::tools::CoreKeepAwake none(0);
    CHECK(none.spinning() == 0);
    CHECK(none.error().empty());
    CHECK(threads_with_policy(SCHED_IDLE) == before);
  }
  const int cpus = mrt::tools::CoreKeepAwake::available_cpus();
  REQUIRE(cpus >= 1);
  {
    // More threads than CPUs share them in turn; each runs at SCHED_IDLE
    // (an unprivileged process may always lower its own priority).
    const mrt::tools::CoreKeepAwake awake(cpus + 1);
    CHECK(awake.error().empty());
    CHECK(awake.spinning() == cpus + 1);
    CHECK(threads_with_policy(SCHED_IDLE) == before + cpus + 1);
  }
  // The destructor stopped and joined them.
  CHECK(threads_with_policy(SCHED_IDLE) == before);
}
