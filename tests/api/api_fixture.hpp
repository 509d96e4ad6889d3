// Shared set-up of the API tests: one PoCL context for the whole run, a
// tracker built from a parameter tweak, frames scored as score.py does.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "mrt/mrt.h"
#include "pose_score.hpp"
#include "truth_json.hpp"

namespace mrt_test {

inline mrt_context *shared_context() {
  static std::unique_ptr<mrt_context, void (*)(mrt_context *)> ctx{nullptr, mrt_context_destroy};
  if (!ctx) {
    mrt_context *c = nullptr;
    const char *spec = std::getenv("MRT_TEST_DEVICE");
    mrt_status s = mrt_context_create(spec ? spec : "pocl", &c);
    INFO(mrt_last_error());
    REQUIRE(s == MRT_SUCCESS);
    ctx.reset(c);
  }
  return ctx.get();
}

inline std::string testdata(const std::string &rel) {
  const char *root = std::getenv("MRT_TESTDATA");
  return std::string(root ? root : "../shared/testdata") + "/" + rel;
}

using Tracker = std::unique_ptr<mrt_tracker, void (*)(mrt_tracker *)>;

inline Tracker make_tracker(const mrt_params &p) {
  mrt_tracker *t = nullptr;
  mrt_status s = mrt_tracker_create(shared_context(), &p, &t);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  return Tracker(t, mrt_tracker_destroy);
}

inline std::vector<mrt_pose> track(mrt_tracker *t, const std::vector<uint8_t> &frame,
                                   mrt_frame_info *info = nullptr) {
  std::vector<mrt_pose> poses(4096);
  size_t n = 0;
  mrt_status s = mrt_track_frame(t, frame.data(), frame.size(), poses.data(), poses.size(), &n, info);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  poses.resize(n);
  return poses;
}

inline std::vector<mrt::tools::ScoredPose> scored(const std::vector<mrt_pose> &poses) {
  std::vector<mrt::tools::ScoredPose> out;
  for (const auto &p : poses) out.push_back({p.id, p.x, p.y, p.heading, true});
  return out;
}

// The worst single robot of the matched pairs, which an RMS over many
// robots hides: one robot 20 degrees off among 64 exact ones is an RMS of
// 2.5 degrees, and 4 px off an RMS of 0.5 px.
struct WorstError {
  double pos_px = 0, heading_deg = 0;
  int matched = 0;

  void add(const mrt::tools::Truth &truth, const std::vector<mrt::tools::ScoredPose> &poses,
           const mrt::tools::FrameScore &fs) {
    for (const auto &m : fs.matches) {
      const auto &g = truth.robots[m.truth_index];
      const auto &d = poses[m.pose_index];
      pos_px = std::max(pos_px, std::hypot(d.x - g.x, d.y - g.y));
      // A heading that is not a number is as wrong as can be.
      const double e = std::abs(std::atan2(std::sin(d.heading - g.heading), std::cos(d.heading - g.heading)));
      heading_deg = std::max(heading_deg, std::isfinite(e) ? e * 180.0 / M_PI : 180.0);
      ++matched;
    }
  }
};

// Pose accuracy on ideal frames, where the tracker is exact: the RMS with
// margin over what it achieves (small16 0.023 px / 0.2 deg, arena64
// 0.021 px / 0.26 deg, rggb-r17 0.034 px / 0.12 deg) and every single
// robot within 1 px and 5 degrees. Over a handful of robots the RMS is
// near the worst robot's error: sets that small pass a larger
// `heading_rms_deg` (1024 px, 4 robots: 0.48 deg, its worst robot 0.95).
inline void check_ideal_accuracy(const mrt::tools::Summary &s, const WorstError &w, double heading_rms_deg = 0.5) {
  INFO("pos rms " << s.pos_rms_px << " max " << w.pos_px << " px, heading rms " << s.heading_rms_deg.value_or(-1)
                  << " max " << w.heading_deg << " deg over " << w.matched << " robots");
  CHECK(w.matched == s.tp);
  CHECK(s.pos_rms_px <= 0.05);
  REQUIRE(s.heading_rms_deg.has_value());
  CHECK(*s.heading_rms_deg <= heading_rms_deg);
  CHECK(w.pos_px <= 1.0);
  CHECK(w.heading_deg <= 5.0);
}

}  // namespace mrt_test
