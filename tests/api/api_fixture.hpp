// Shared set-up of the API tests: one PoCL context for the whole run, a
// tracker built from a parameter tweak, frames scored as score.py does.
#pragma once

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

}  // namespace mrt_test
