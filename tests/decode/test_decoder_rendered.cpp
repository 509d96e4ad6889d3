// The decoder on frames from our own renderer (tools/render): every ID at
// many headings, both radii, all Bayer patterns, touching pairs, rings cut
// by the frame border, tiled sources, blue rings and distractors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <random>

#include "decode/decode_all.hpp"
#include "decode/pose_decoder.hpp"
#include "decode/white_balance.hpp"
#include "marker_renderer.hpp"
#include "robot_once.hpp"
#include "test_support.hpp"

using namespace mrt::decode;
namespace render = mrt::render;

namespace {

using mrt_test::cluster_at;

struct Outcome {
  mrt_test::ErrorStats stats;
  int trials = 0, misses = 0;
  std::vector<std::string> notes;  // misses and bad decodes, printed by report()
  void note(const std::string& s) { notes.push_back(s); }
};

// Decodes every robot of `scene` from a start off by up to `offset_r` R.
void decode_scene(const render::SceneSpec& scene, int num_colors, double offset_r, std::mt19937& rng,
                  Outcome& out) {
  const render::RenderedFrame frame = render::render_scene(scene);
  const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
  DecoderConfig cfg;
  cfg.radius_px = static_cast<float>(scene.radius_px);
  cfg.bayer = scene.bayer;
  cfg.num_colors = num_colors;
  std::uniform_real_distribution<double> off(-offset_r * scene.radius_px, offset_r * scene.radius_px);
  for (const render::RobotSpec& r : scene.robots) {
    const int color = r.color == MRT_COLOR_BLUE ? 1 : 0;
    DecodedPose p;
    DecodeDiagnostics diag;
    ++out.trials;
    if (!decode_pose(src, cfg, cluster_at(r.x + off(rng), r.y + off(rng), color), p, &diag)) {
      ++out.misses;
      out.note("id " + std::to_string(r.id) + " at (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
               ") rejected: " + diag.reject);
      continue;
    }
    const int want = r.id + (color ? 64 : 0);
    CHECK(std::abs(p.heading) <= static_cast<float>(M_PI));
    CHECK(p.confidence > 0.0f);
    CHECK(p.confidence <= 1.0f);
    const double dpos = std::hypot(p.x - r.x, p.y - r.y);
    out.stats.add(dpos, p.heading - r.heading, p.id == want && p.color == r.color);
    if (p.id != want || dpos > 0.5)
      out.note("id " + std::to_string(want) + " at (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
               ") got " + std::to_string(p.id) + " dpos " + std::to_string(dpos) + " dhead " +
               std::to_string(mrt_test::wrap_angle(p.heading - r.heading) * 180 / M_PI) + " margin " +
               std::to_string(diag.id_margin));
  }
}

// All 64 IDs on a grid, 4R apart, headings spread by the golden angle.
render::SceneSpec id_grid(double radius, mrt_bayer bayer, int variant) {
  render::SceneSpec s;
  s.radius_px = radius;
  s.bayer = bayer;
  const int pitch = static_cast<int>(std::ceil(4 * radius));
  s.width = s.height = (8 * pitch + 2 * pitch + 3) & ~3;
  s.seed = 100 + variant;
  for (int id = 0; id < 64; ++id) {
    render::RobotSpec r;
    r.id = id;
    r.x = pitch * (1.5 + id % 8) + 0.37 * variant;
    r.y = pitch * (1.5 + id / 8) + 0.21 * variant;
    r.heading = mrt_test::wrap_angle(id * 2.399963 + variant * 1.7 + 0.05);
    s.robots.push_back(r);
  }
  return s;
}

void report(const char* what, const Outcome& o) {
  std::printf("[decode] rendered %-26s robots %4d  misses %d  pos RMS %.3f px (max %.3f)  heading RMS %.3f deg (max %.2f)  ID %.2f %%\n",
              what, o.trials, o.misses, o.stats.pos_rms(), o.stats.pos_max, o.stats.head_rms_deg(),
              o.stats.head_max, 100 * o.stats.id_rate());
  for (size_t i = 0; i < o.notes.size() && i < 12; ++i) std::printf("    %s\n", o.notes[i].c_str());
}

// The RMS with margin over what the decoder achieves on ideal frames
// (0.018..0.032 px, 0.20..0.32 deg), and every single robot within 1 px
// and 5 degrees, which an RMS over hundreds of robots would not notice.
void check_accuracy(const Outcome& o, double pos_rms = 0.05, double head_rms = 0.5) {
  CHECK(o.misses == 0);
  CHECK(o.stats.pos_rms() <= pos_rms);
  CHECK(o.stats.head_rms_deg() <= head_rms);
  CHECK(o.stats.pos_max <= 1.0);
  CHECK(o.stats.head_max <= 5.0);
  CHECK(o.stats.id_ok == o.stats.n);
}

}  // namespace

TEST_CASE("rendered: all IDs at many headings, R = 13 and 17, every Bayer pattern", "[decode][rendered]") {
  struct Case {
    double radius;
    mrt_bayer bayer;
    const char* name;
  };
  const Case cases[] = {{13, MRT_BAYER_GRBG, "R=13 GRBG"}, {17, MRT_BAYER_RGGB, "R=17 RGGB"},
                        {13, MRT_BAYER_BGGR, "R=13 BGGR"}, {17, MRT_BAYER_GBRG, "R=17 GBRG"}};
  for (const Case& c : cases) {
    std::mt19937 rng(static_cast<unsigned>(c.radius * 10 + c.bayer));
    Outcome o;
    for (int variant = 0; variant < 4; ++variant) decode_scene(id_grid(c.radius, c.bayer, variant), 1, 0.3, rng, o);
    report(c.name, o);
    check_accuracy(o);
  }
}

TEST_CASE("rendered: noisier, blurrier frames with uneven camera gains", "[decode][rendered]") {
  std::mt19937 rng(77);
  Outcome o;
  for (int variant = 0; variant < 2; ++variant) {
    render::SceneSpec s = id_grid(13, MRT_BAYER_GRBG, variant + 10);
    s.noise_sigma = 6;
    s.blur_sigma = 1.0;
    s.light_gradient = 0.3;
    const double gains[4] = {0.75, 1.2, 0.9, 1.05};
    std::copy(gains, gains + 4, s.camera_gain);
    decode_scene(s, 1, 0.3, rng, o);
  }
  report("R=13 noise 6 blur 1.0", o);
  check_accuracy(o, 0.1, 1.0);  // not ideal: measured 0.037 px, 0.40 deg
}

TEST_CASE("rendered: markers too small for their blur are unknown, not misread", "[decode][rendered]") {
  // R = 8 with 1.2 px blur: cells of 1.6 px blend into their neighbours.
  // The ring is still found: the robot is reported, its ID unknown where
  // the cells cannot be told apart, never another robot's.
  std::mt19937 rng(5);
  int decoded = 0, wrong = 0, unknown = 0;
  for (int variant = 0; variant < 2; ++variant) {
    render::SceneSpec s = id_grid(8, MRT_BAYER_GRBG, variant + 20);
    s.blur_sigma = 1.2;
    const render::RenderedFrame frame = render::render_scene(s);
    const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
    DecoderConfig cfg;
    cfg.radius_px = 8;
    for (const auto& r : s.robots) {
      DecodedPose p;
      if (!decode_pose(src, cfg, cluster_at(r.x + 1, r.y - 1), p)) continue;
      ++decoded;
      unknown += p.id == MRT_ID_UNKNOWN;
      wrong += p.id != MRT_ID_UNKNOWN && p.id != r.id;
    }
  }
  std::printf("[decode] rendered R=8 blur 1.2: %d of 128 decoded, %d unknown, %d wrong\n", decoded, unknown, wrong);
  CHECK(decoded == 128);
  CHECK(wrong == 0);
}

// What the decoder makes of robots under cables: those reported, read,
// misread, and with a heading (and its squared error, deg^2).
struct CableOutcome {
  int reported = 0, read = 0, wrong = 0, headed = 0;
  double head2 = 0;
  double head_rms() const { return std::sqrt(head2 / std::max(headed, 1)); }
};

// Decodes every robot of two variants of the ID grid (variant0 and the
// next), each under the cable cable_of(robot, R, variant) lays over it,
// from a start off by (1, -1) px.
template <typename CableOf>
CableOutcome decode_under_cables(int variant0, CableOf cable_of) {
  CableOutcome out;
  for (int variant = 0; variant < 2; ++variant) {
    render::SceneSpec s = id_grid(13, MRT_BAYER_GRBG, variant0 + variant);
    for (const render::RobotSpec& r : s.robots) s.cables.push_back(cable_of(r, s.radius_px, variant));
    const render::RenderedFrame frame = render::render_scene(s);
    const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
    DecoderConfig cfg;
    for (const auto& r : s.robots) {
      DecodedPose p;
      if (!decode_pose(src, cfg, cluster_at(r.x + 1, r.y - 1), p)) continue;
      ++out.reported;
      CHECK(std::hypot(p.x - r.x, p.y - r.y) < 0.3);
      out.read += p.id == r.id;
      out.wrong += p.id != MRT_ID_UNKNOWN && p.id != r.id;
      if (!std::isnan(p.heading)) {
        ++out.headed;
        const double d = mrt_test::wrap_angle(p.heading - r.heading) * 180 / M_PI;
        out.head2 += d * d;
      }
    }
  }
  return out;
}

TEST_CASE("rendered: a cable across the pentagon is masked, the robot kept, never misread", "[decode][rendered]") {
  // A 4 px cable through each marker's centre hides the pentagon, so the
  // heading the disc's white regions are found from is unsure: the cable is
  // found from the two runs of gaps it breaks in the ring.
  const CableOutcome o = decode_under_cables(30, [](const render::RobotSpec& r, double, int) {
    render::Cable c;
    c.x = r.x;
    c.y = r.y;
    c.angle = r.heading + 0.6 + 0.05 * r.id;
    c.half_length = 40;
    c.width = 4;
    return c;
  });
  std::printf("[decode] rendered cable over the pentagon: %d of 128 reported, %d read, %d wrong, heading %d (RMS %.2f deg)\n",
              o.reported, o.read, o.wrong, o.headed, o.head_rms());
  // Measured: 128 reported, 30 read, 2 wrong (cells at the cable's edge
  // read black; issue 11 allows 1 % wrong under cables), 108 with a
  // heading at 2.8 deg RMS. With the ring's gaps alone (before the floor
  // beyond the ring was looked at): 22 read, 1 wrong, 101 headings at 3.5
  // deg; before the ring's gaps gave the cable's line, 26 were wrong and
  // the headings 40 deg RMS.
  CHECK(o.reported == 128);
  CHECK(o.wrong <= 2);
  CHECK(o.read >= 26);
  CHECK(o.headed >= 90);
  CHECK(o.head_rms() < 5.0);
}

TEST_CASE("rendered: a cable along the marker's axis is found on the floor, never misread", "[decode][rendered]") {
  // A 2 px cable along the pentagon and barcode axis crosses the white
  // disc hardly at all, so its dark pixels there make no line, and it
  // breaks the ring at one or two rays, or none: the floor shows it
  // beyond the ring at both ends. Unmasked, it reads white cells black,
  // surely.
  const CableOutcome o = decode_under_cables(40, [](const render::RobotSpec& r, double radius, int variant) {
    render::Cable c;
    // Across the axis by -0.1, 0 or 0.1 R, turned from it by up to 6 deg.
    const double across = 0.1 * ((r.id + variant) % 3 - 1) * radius;
    c.x = r.x - std::sin(r.heading) * across;
    c.y = r.y + std::cos(r.heading) * across;
    c.angle = r.heading + 0.05 * ((r.id % 5) - 2);
    c.half_length = 2 * radius;  // (not over the neighbours 4 R away)
    c.width = 2;
    return c;
  });
  std::printf("[decode] rendered cable along the axis: %d of 128 reported, %d read, %d wrong\n", o.reported, o.read,
              o.wrong);
  // Measured: 128 reported, 11 read, 1 wrong (the cells the cable hides
  // are unknown); before the floor was looked at, 13 read and 44 wrong.
  CHECK(o.reported == 128);
  CHECK(o.wrong <= 1);
  CHECK(o.read >= 8);
}

TEST_CASE("rendered: touching pairs, starts pushed towards the neighbour", "[decode][rendered]") {
  for (double radius : {13.0, 17.0}) {
    render::SceneSpec s;
    s.radius_px = radius;
    s.width = s.height = 1024;
    s.seed = 9;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ang(-M_PI, M_PI);
    const double pitch = 6 * radius;
    int id = 0;
    for (double y = 2 * radius; y + 2 * radius < s.height; y += pitch)
      for (double x = 2 * radius; x + 4 * radius < s.width; x += pitch) {
        const double a = ang(rng);
        render::RobotSpec r1, r2;
        r1.id = id++ % 64;
        r2.id = id++ % 64;
        r1.x = x;
        r1.y = y;
        r2.x = x + 2.0 * radius * std::cos(a) * 1.0;
        r2.y = y + 2.0 * radius * std::sin(a) * 1.0;
        r1.heading = ang(rng);
        r2.heading = ang(rng);
        if (r2.x < 2 * radius || r2.y < 2 * radius || r2.x > s.width - 2 * radius || r2.y > s.height - 2 * radius) continue;
        s.robots.push_back(r1);
        s.robots.push_back(r2);
      }
    const render::RenderedFrame frame = render::render_scene(s);
    const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
    DecoderConfig cfg;
    cfg.radius_px = static_cast<float>(radius);
    Outcome o;
    for (size_t i = 0; i < s.robots.size(); ++i) {
      const render::RobotSpec& r = s.robots[i];
      const render::RobotSpec& n = s.robots[i ^ 1];
      // 0.35 R towards the neighbour: the worst coarse centre.
      const double ux = (n.x - r.x) / (2 * radius), uy = (n.y - r.y) / (2 * radius);
      DecodedPose p;
      DecodeDiagnostics diag;
      ++o.trials;
      if (!decode_pose(src, cfg, cluster_at(r.x + 0.35 * radius * ux, r.y + 0.35 * radius * uy), p, &diag)) {
        ++o.misses;
        o.note("touching id " + std::to_string(r.id) + " rejected: " + diag.reject);
        continue;
      }
      o.stats.add(std::hypot(p.x - r.x, p.y - r.y), p.heading - r.heading, p.id == r.id);
    }
    report(radius == 13 ? "touching pairs R=13" : "touching pairs R=17", o);
    CHECK(o.trials > 60);
    check_accuracy(o);
  }
}

TEST_CASE("rendered: rings cut by the frame border", "[decode][rendered]") {
  render::SceneSpec s;
  s.radius_px = 13;
  s.width = 1280;
  s.height = 960;
  s.seed = 4;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI);
  int id = 0;
  // Centres 0.9 R .. 1.3 R from an edge: part of the ring is outside.
  const double dists[4] = {0.9, 1.0, 1.15, 1.3};
  for (int j = 0; j < 4; ++j) {
    const double d = dists[j];
    for (int k = 0; k < 6; ++k) {
      const double along = 40 + 50 * (6 * j + k);
      const double e = d * s.radius_px;
      const double xs[4] = {e, s.width - 1 - e, along, along};
      const double ys[4] = {along * 0.7, along * 0.7, e, s.height - 1 - e};
      for (int side = 0; side < 4; ++side) {
        render::RobotSpec r;
        r.id = id++ % 64;
        r.x = xs[side];
        r.y = ys[side];
        r.heading = ang(rng);
        s.robots.push_back(r);
      }
    }
  }
  Outcome o;
  decode_scene(s, 1, 0.2, rng, o);
  report("border-cut rings R=13", o);
  // Part of each ring is off the frame: measured 0.022 px, 0.53 deg RMS.
  check_accuracy(o, 0.05, 1.0);
}

TEST_CASE("rendered: blue rings with two colours, and colour mismatch rejected", "[decode][rendered]") {
  render::SceneSpec s = id_grid(13, MRT_BAYER_GRBG, 3);
  for (size_t i = 0; i < s.robots.size(); ++i)
    if (i % 2) s.robots[i].color = MRT_COLOR_BLUE;
  std::mt19937 rng(12);
  Outcome o;
  decode_scene(s, 2, 0.3, rng, o);
  report("red + blue R=13", o);
  check_accuracy(o);

  const render::RenderedFrame frame = render::render_scene(s);
  const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
  DecoderConfig cfg;
  cfg.num_colors = 2;
  int wrong = 0;
  for (const auto& r : s.robots) {
    DecodedPose p;
    // A cluster of the other colour on this robot is no marker of that colour.
    wrong += decode_pose(src, cfg, cluster_at(r.x, r.y, r.color == MRT_COLOR_BLUE ? 0 : 1), p);
  }
  CHECK(wrong == 0);
  cfg.num_colors = 1;
  int blue_with_one_colour = 0;
  for (const auto& r : s.robots) {
    DecodedPose p;
    blue_with_one_colour += decode_pose(src, cfg, cluster_at(r.x, r.y, 1), p);
  }
  CHECK(blue_with_one_colour == 0);
}

TEST_CASE("rendered: tiled source decodes robots on the camera seams", "[decode][rendered]") {
  render::SceneSpec s;
  s.width = s.height = 2048;
  s.radius_px = 13;
  s.seed = 21;
  s.camera_gain[1] = 1.15;
  s.camera_gain[2] = 0.85;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), jitter(-9, 9);
  for (int k = 0; k < 32; ++k) {
    render::RobotSpec r;
    r.id = (k * 5) % 64;
    const bool vertical_seam = k % 2 == 0;
    r.x = vertical_seam ? 1024 + jitter(rng) : 100 + 60 * k;
    r.y = vertical_seam ? 100 + 60 * k : 1024 + jitter(rng);
    r.heading = ang(rng);
    s.robots.push_back(r);
  }
  const render::RenderedFrame frame = render::render_scene(s);
  std::vector<uint8_t> tiles[4];
  for (int t = 0; t < 4; ++t) {
    tiles[t].resize(1024 * 1024);
    for (int y = 0; y < 1024; ++y)
      std::copy_n(&frame.mosaic[static_cast<size_t>(y + (t / 2) * 1024) * 2048 + (t % 2) * 1024], 1024,
                  &tiles[t][static_cast<size_t>(y) * 1024]);
  }
  const uint8_t* ptrs[4] = {tiles[0].data(), tiles[1].data(), tiles[2].data(), tiles[3].data()};
  const MosaicSource one(frame.mosaic.data(), 2048, 2048, 2048), four(ptrs, 2048, 2048, 1024);
  std::vector<Cluster> clusters;
  for (const auto& r : s.robots) clusters.push_back(cluster_at(r.x + jitter(rng) * 0.4, r.y + jitter(rng) * 0.4));
  DecoderConfig cfg;
  const auto a = decode_all(one, cfg, clusters, 2).poses;
  const auto b = decode_all(four, cfg, clusters, 0).poses;
  REQUIRE(a.size() == s.robots.size());
  REQUIRE(b.size() == a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].x == b[i].x);
    CHECK(a[i].y == b[i].y);
    CHECK(a[i].heading == b[i].heading);
    CHECK(a[i].id == b[i].id);
  }
  // Equal to the untiled decode is not enough: both could be wrong the same
  // way. Each seam robot is decoded once, where the scene put it.
  std::vector<mrt_test::TruthRobot> truth;
  for (const auto& r : s.robots) truth.push_back({r.id, r.x, r.y, r.heading, 0});
  mrt_test::check_each_robot_once(truth, b, 1.0, 5.0);
}

namespace {

// 32 robots across the 2 x 2 camera seams of a 2048 x 2048 frame: 15 on
// the vertical seam, 16 on the horizontal one, one on the corner of all
// four cameras, 62 px apart along each seam.
render::SceneSpec seam_scene(uint64_t seed) {
  render::SceneSpec s;
  s.width = s.height = 2048;
  s.radius_px = 13;
  s.seed = seed;
  s.noise_sigma = 3;
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), jitter(-6, 6);
  auto add = [&](double x, double y) {
    render::RobotSpec r;
    r.id = (static_cast<int>(s.robots.size()) * 7 + 3) % 64;
    r.x = x;
    r.y = y;
    r.heading = ang(rng);
    s.robots.push_back(r);
  };
  add(1024 + 3, 1024 - 4);
  for (int j = 0, on_vertical = 0, on_horizontal = 0; j < 32; ++j) {
    const double along = 70 + 62 * j;
    if (std::abs(along - 1024) < 60) continue;
    if (on_vertical++ < 15) add(1024 + jitter(rng), along);
    if (on_horizontal++ < 16) add(along, 1024 + jitter(rng));
  }
  return s;
}

// How the robots of a scene decode, each from a start 1.8 px off it.
struct RobotReads {
  int right = 0, unknown = 0, wrong = 0, lost = 0;
  std::vector<DecodedPose> poses;  // in the scene's order, lost ones default
};

RobotReads read_robots(const render::SceneSpec& s, const DecoderConfig& cfg) {
  const render::RenderedFrame frame = render::render_scene(s);
  const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
  RobotReads out;
  for (const render::RobotSpec& r : s.robots) {
    DecodedPose p;
    if (!decode_pose(src, cfg, cluster_at(r.x + 1.5, r.y - 1.0), p)) {
      ++out.lost;
      out.poses.push_back(DecodedPose{});
      continue;
    }
    out.poses.push_back(p);
    if (p.id == r.id)
      ++out.right;
    else if (p.id < 0)
      ++out.unknown;
    else
      ++out.wrong;
  }
  return out;
}

}  // namespace

TEST_CASE("rendered: robots across the seams of cameras that differ are read on each camera's levels",
          "[decode][rendered]") {
  // Four cameras of one tiled rig, as unlike as a real rig's: exposure
  // 0.7..1.3 and each channel up to 25 % off. Across a seam the disc's white
  // then differs by up to 2x between its two sides.
  render::SceneSpec s = seam_scene(31);
  const double exposure[4] = {1.0, 0.7, 1.3, 0.85};
  const double tint[4][3] = {{1.0, 1.0, 1.0}, {1.25, 0.9, 0.8}, {0.8, 1.1, 1.2}, {1.1, 0.8, 1.25}};
  for (int k = 0; k < 4; ++k) {
    s.exposure[k] = exposure[k];
    for (int c = 0; c < 3; ++c) s.white_balance[k][c] = tint[k][c];
  }
  const render::RenderedFrame frame = render::render_scene(s);
  const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
  // The tracker's white balance: the 2 x 2 camera regions, gains measured on the frame.
  WhiteBalance wb;
  wb.grid = make_region_grid(2048, 2048, 2, 2);
  wb.gains = grey_world_gains(src, MRT_BAYER_GRBG, wb.grid);
  DecoderConfig cfg;
  cfg.white_balance = &wb;
  const RobotReads reads = read_robots(s, cfg);
  INFO("right " << reads.right << ", unknown " << reads.unknown << ", wrong " << reads.wrong << ", lost "
                << reads.lost);
  CHECK(reads.lost == 0);
  CHECK(reads.wrong == 0);
  // Read on one set of levels for the whole disc, 10 of these 32 were
  // unknown.
  CHECK(reads.right >= 31);
}

TEST_CASE("rendered: robots across the seams of matched cameras read as without the seams",
          "[decode][rendered]") {
  // Cameras alike: the sides' levels agree within the deadband, so no disc
  // is read again, and every pose is the one read without camera regions.
  const render::SceneSpec s = seam_scene(32);
  WhiteBalance wb;
  wb.grid = make_region_grid(2048, 2048, 2, 2);
  wb.gains.assign(4, ChannelGains{});
  DecoderConfig with_regions, without;
  with_regions.white_balance = &wb;
  const RobotReads a = read_robots(s, with_regions), b = read_robots(s, without);
  CHECK(a.right == 32);
  REQUIRE(a.poses.size() == b.poses.size());
  for (size_t i = 0; i < a.poses.size(); ++i) {
    CHECK(a.poses[i].x == b.poses[i].x);
    CHECK(a.poses[i].y == b.poses[i].y);
    CHECK(a.poses[i].heading == b.poses[i].heading);
    CHECK(a.poses[i].id == b.poses[i].id);
  }
}

TEST_CASE("rendered: an all-white barcode is read where the white clips", "[decode][rendered]") {
  // At 2x exposure the disc's white clips, and the barcode of ID 0 is all
  // white: every cell pixel is clipped, so the fit's first round (clipped
  // pixels left out) has no cell pixels at all where none of them escaped
  // the clip. The fit used to fail there: here 2 of the 9 ID-0 markers were
  // unread, in the robustness table's 2.0 x exposure set every ID-0 one.
  render::SceneSpec s;
  s.width = s.height = 1024;
  s.radius_px = 13;
  s.seed = 41;
  s.noise_sigma = 3;
  for (double& e : s.exposure) e = 2.0;
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), jitter(-8, 8);
  for (int k = 0; k < 16; ++k) {
    render::RobotSpec r;
    r.id = k % 2 ? 0 : k;  // ID 0 at every odd k, and k = 0
    r.x = 128 + 256 * (k % 4) + jitter(rng);
    r.y = 128 + 256 * (k / 4) + jitter(rng);
    r.heading = ang(rng);
    s.robots.push_back(r);
  }
  const RobotReads reads = read_robots(s, DecoderConfig{});
  INFO("right " << reads.right << ", unknown " << reads.unknown << ", wrong " << reads.wrong << ", lost "
                << reads.lost);
  CHECK(reads.lost == 0);
  CHECK(reads.wrong == 0);
  int zeros = 0, zeros_read = 0;
  for (size_t i = 0; i < s.robots.size(); ++i) {
    zeros += s.robots[i].id == 0;
    zeros_read += s.robots[i].id == 0 && reads.poses[i].id == 0;
  }
  CHECK(zeros == 9);
  CHECK(zeros_read == zeros);
}

TEST_CASE("rendered: distractors are rejected", "[decode][rendered]") {
  for (double radius : {13.0, 17.0}) {
    render::SceneSpec s;
    s.radius_px = radius;
    s.width = s.height = 1024;
    s.seed = 31;
    const double R = radius;
    std::vector<std::pair<double, double>> points;
    double x = 3 * R, y = 3 * R;
    auto next = [&] {
      x += 6 * R;
      if (x > s.width - 3 * R) {
        x = 3 * R;
        y += 6 * R;
      }
    };
    // Discs of every size near the ring's, a ring-width line, rectangles.
    for (double a : {0.6, 0.84, 0.92, 1.0, 1.1, 1.3, 2.0}) {
      render::Distractor d;
      d.kind = render::Distractor::Disc;
      d.x = x;
      d.y = y;
      d.a = a * R;
      s.distractors.push_back(d);
      points.emplace_back(x, y);
      next();
    }
    for (double b : {0.08, 0.16, 0.3}) {
      render::Distractor d;
      d.kind = render::Distractor::Line;
      d.x = x;
      d.y = y;
      d.a = 2 * R;
      d.b = b * R;
      d.angle = 0.4;
      s.distractors.push_back(d);
      points.emplace_back(x, y);
      points.emplace_back(x + R * std::cos(0.4 + M_PI / 2), y + R * std::sin(0.4 + M_PI / 2));
      next();
    }
    for (double a : {1.0, 2.0}) {
      render::Distractor d;
      d.kind = render::Distractor::Rect;
      d.x = x;
      d.y = y;
      d.a = a * R;
      d.b = R;
      d.angle = 0.2;
      s.distractors.push_back(d);
      points.emplace_back(x, y);
      points.emplace_back(x + a * R, y);
      next();
    }
    const render::RenderedFrame frame = render::render_scene(s);
    const MosaicSource src(frame.mosaic.data(), frame.width, frame.height, frame.width);
    DecoderConfig cfg;
    cfg.radius_px = static_cast<float>(radius);
    int tried = 0, accepted = 0;
    for (const auto& p : points)
      for (double dx : {-0.3, 0.0, 0.3})
        for (double dy : {-0.3, 0.0, 0.3}) {
          DecodedPose pose;
          DecodeDiagnostics diag;
          ++tried;
          if (decode_pose(src, cfg, cluster_at(p.first + dx * R, p.second + dy * R), pose, &diag)) {
            ++accepted;
            UNSCOPED_INFO("R " << R << ": distractor at (" << p.first << ", " << p.second << ") accepted as id "
                               << pose.id);
          }
        }
    std::printf("[decode] rendered distractors R=%.0f: %d starts, %d accepted\n", R, tried, accepted);
    CHECK(accepted == 0);
  }
}

TEST_CASE("decoder: bad input never crashes", "[decode]") {
  std::vector<uint8_t> flat(256 * 256, 128);
  const MosaicSource src(flat.data(), 256, 256, 256);
  DecoderConfig cfg;
  DecodedPose p;
  CHECK_FALSE(decode_pose(src, cfg, cluster_at(std::nan(""), 10), p));
  CHECK_FALSE(decode_pose(src, cfg, cluster_at(10, INFINITY), p));
  CHECK_FALSE(decode_pose(src, cfg, cluster_at(-1e9, 5), p));
  CHECK_FALSE(decode_pose(src, cfg, cluster_at(0, 0), p));
  CHECK_FALSE(decode_pose(src, cfg, cluster_at(255, 255), p));
  CHECK_FALSE(decode_pose(src, cfg, cluster_at(128, 128, 3), p));
  CHECK_FALSE(decode_pose(MosaicSource(), cfg, cluster_at(128, 128), p));
  DecoderConfig bad = cfg;
  bad.radius_px = std::nanf("");
  CHECK_FALSE(decode_pose(src, bad, cluster_at(128, 128), p));
  bad.radius_px = 0;
  CHECK_FALSE(decode_pose(src, bad, cluster_at(128, 128), p));
  bad = cfg;
  bad.bayer = static_cast<mrt_bayer>(17);
  CHECK_FALSE(decode_pose(src, bad, cluster_at(128, 128), p));
  // A tiny frame, smaller than one crop.
  const MosaicSource tiny(flat.data(), 6, 6, 6);
  CHECK_FALSE(decode_pose(tiny, cfg, cluster_at(3, 3), p));
  CHECK(decode_all(src, cfg, {}, 0).poses.empty());
}
