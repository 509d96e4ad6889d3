// The decoder on the shared sample frames (an independent renderer): every
// truth robot from a perturbed coarse centre, and points on red distractors.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <random>

#include <opencv2/imgproc.hpp>

#include "decode/decode_all.hpp"
#include "decode/opencv_reference.hpp"
#include "decode/pose_decoder.hpp"
#include "robot_once.hpp"
#include "test_support.hpp"

using namespace mrt::decode;
using mrt_test::Frame;

namespace {

DecoderConfig config_of(const Frame& f) {
  DecoderConfig cfg;
  cfg.radius_px = static_cast<float>(f.radius);
  cfg.bayer = f.bayer;
  cfg.num_colors = 1;
  return cfg;
}

using mrt_test::cluster_at;

struct SetResult {
  mrt_test::ErrorStats stats;
  int trials = 0, misses = 0;
  double seconds = 0;
};

// Perturbed starts: uniform in +-0.3 R, and the 2x-downscale case (centre
// rounded to the even grid, then up to 3 px off).
SetResult decode_truth(const std::vector<Frame>& frames, bool downscale_like) {
  SetResult res;
  std::mt19937 rng(1234);
  for (const Frame& f : frames) {
    const MosaicSource src(f.pixels.data(), f.width, f.height, f.width);
    const DecoderConfig cfg = config_of(f);
    std::uniform_real_distribution<double> off(-0.3 * f.radius, 0.3 * f.radius);
    std::uniform_int_distribution<int> px(-3, 3);
    for (const auto& t : f.robots) {
      for (int trial = 0; trial < 4; ++trial) {
        double x = t.x + off(rng), y = t.y + off(rng);
        if (downscale_like) {
          x = 2 * std::round(t.x / 2) + px(rng);
          y = 2 * std::round(t.y / 2) + px(rng);
        }
        DecodedPose p;
        DecodeDiagnostics diag;
        const auto t0 = std::chrono::steady_clock::now();
        const bool ok = decode_pose(src, cfg, cluster_at(x, y), p, &diag);
        res.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++res.trials;
        if (!ok) {
          ++res.misses;
          UNSCOPED_INFO(f.name << " id " << t.id << " at (" << t.x << ", " << t.y << ") rejected: " << diag.reject
                                << " r_in " << diag.r_inner << " r_out " << diag.r_outer << " res " << diag.ring_residual
                                << " good " << diag.rays_good << "/" << diag.rays_visible << " pent " << diag.pentagon_score);
          continue;
        }
        const double dpos = std::hypot(p.x - t.x, p.y - t.y);
        res.stats.add(dpos, p.heading - t.heading, p.id == t.id);
        if (p.id != t.id || dpos > 1.0)
          UNSCOPED_INFO(f.name << " id " << t.id << " got " << p.id << " dpos " << dpos << " dhead "
                                << mrt_test::wrap_angle(p.heading - t.heading) * 180 / M_PI << " margin "
                                << diag.id_margin);
      }
    }
  }
  return res;
}

void check_set(const std::string& set, size_t expected_frames) {
  const std::vector<Frame> frames = mrt_test::load_set(set);
  REQUIRE(frames.size() == expected_frames);
  for (bool downscale_like : {false, true}) {
    const SetResult r = decode_truth(frames, downscale_like);
    std::printf("[decode] %-9s %-10s trials %4d  misses %d  pos RMS %.3f px (max %.3f)  heading RMS %.3f deg (max %.2f)"
                "  ID %.2f %%  %.1f us/robot\n",
                set.c_str(), downscale_like ? "downscale" : "+-0.3R", r.trials, r.misses, r.stats.pos_rms(),
                r.stats.pos_max, r.stats.head_rms_deg(), r.stats.head_max, 100 * r.stats.id_rate(),
                1e6 * r.seconds / std::max(1, r.trials));
    CHECK(r.misses == 0);
    // Measured: small16 0.023 px / 0.19 deg, arena64 0.021 / 0.26,
    // rggb-r17 0.034 / 0.12; the worst robot 0.074 px, 1.43 deg.
    CHECK(r.stats.pos_rms() <= 0.05);
    CHECK(r.stats.head_rms_deg() <= 0.5);
    CHECK(r.stats.pos_max <= 1.0);
    CHECK(r.stats.head_max <= 5.0);
    CHECK(r.stats.id_ok == r.stats.n);
  }
}

// Points on red things far from every robot: the distractors' inside, edges
// and the floor just outside them, where a circle detector may fire.
std::vector<cv::Point2d> distractor_points(const Frame& f) {
  cv::Mat raw(f.height, f.width, CV_8UC1, const_cast<uint8_t*>(f.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(raw, bgr, opencv_bayer_to_bgr(f.bayer));
  cv::Mat red(f.height, f.width, CV_8UC1);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
      red.at<uint8_t>(y, x) = c[2] - std::max(c[0], c[1]) > 60 ? 255 : 0;
    }
  auto far_from_robots = [&](double x, double y) {
    for (const auto& t : f.robots)
      if (std::hypot(x - t.x, y - t.y) < 2.6 * f.radius) return false;
    return x >= 0 && y >= 0 && x < f.width && y < f.height;
  };
  std::vector<cv::Point2d> pts;
  const int step = std::max(2, static_cast<int>(f.radius / 2));
  const double R = f.radius;
  for (int y = 0; y < f.height; y += step)
    for (int x = 0; x < f.width; x += step) {
      if (!red.at<uint8_t>(y, x)) continue;
      const cv::Point2d cand[] = {{double(x), double(y)}, {x + R, double(y)}, {x - R, double(y)},
                                  {double(x), y + R},     {double(x), y - R}};
      for (const auto& c : cand)
        if (far_from_robots(c.x, c.y)) pts.push_back(c);
    }
  return pts;
}

}  // namespace

TEST_CASE("decoder on small16 (GRBG, R = 13)", "[decode][samples]") { check_set("small16", 4); }
TEST_CASE("decoder on arena64 (GRBG, R = 13, 64 robots)", "[decode][samples]") { check_set("arena64", 3); }
TEST_CASE("decoder on rggb-r17 (RGGB, R = 17)", "[decode][samples]") { check_set("rggb-r17", 2); }

TEST_CASE("decoder rejects red distractors", "[decode][samples]") {
  int total = 0, accepted = 0;
  for (const char* set : {"small16", "arena64", "rggb-r17"}) {
    for (const Frame& f : mrt_test::load_set(set)) {
      const MosaicSource src(f.pixels.data(), f.width, f.height, f.width);
      const DecoderConfig cfg = config_of(f);
      for (const cv::Point2d& p : distractor_points(f)) {
        DecodedPose pose;
        ++total;
        if (decode_pose(src, cfg, cluster_at(p.x, p.y), pose)) {
          ++accepted;
          UNSCOPED_INFO(f.name << ": accepted a distractor point (" << p.x << ", " << p.y << ") as id " << pose.id
                               << " at (" << pose.x << ", " << pose.y << ")");
        }
      }
    }
  }
  std::printf("[decode] distractor points %d, accepted %d\n", total, accepted);
  CHECK(total > 200);
  CHECK(accepted == 0);
}

TEST_CASE("decode_all on the arena frames finds every robot once", "[decode][samples]") {
  for (const Frame& f : mrt_test::load_set("arena64")) {
    const MosaicSource src(f.pixels.data(), f.width, f.height, f.width);
    std::vector<Cluster> clusters;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> off(-0.25 * f.radius, 0.25 * f.radius);
    // Two clusters per robot (a split cluster) must come out as one pose.
    for (const auto& t : f.robots) {
      clusters.push_back(cluster_at(t.x + off(rng), t.y + off(rng)));
      clusters.push_back(cluster_at(t.x + off(rng), t.y + off(rng)));
    }
    clusters.push_back(cluster_at(std::nan(""), 5));
    const auto one = decode_all(src, config_of(f), clusters, 1).poses;
    const auto many = decode_all(src, config_of(f), clusters, 0).poses;
    INFO(f.name);
    REQUIRE(one.size() == f.robots.size());
    REQUIRE(many.size() == one.size());
    // Once each, by ID and place: not a count that a duplicate and a miss
    // could make up.
    mrt_test::check_each_robot_once(f.robots, one, 1.0, 5.0);
    for (size_t i = 0; i < one.size(); ++i) {
      CHECK(one[i].id == many[i].id);
      CHECK(one[i].x == many[i].x);
      CHECK(one[i].heading == many[i].heading);
      if (i) CHECK(one[i - 1].id <= one[i].id);
    }
  }
}
