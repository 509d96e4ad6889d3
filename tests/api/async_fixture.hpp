// Shared by the interop and submit/collect tests: small16's frames, poses
// compared field by field (bitwise, NaN headings equal), one whole frame
// tracked with a capacity that holds every robot.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include "api_fixture.hpp"
#include "pgm_io.hpp"

namespace mrt_test {

struct SampleFrame {
  std::vector<uint8_t> pixels;
  int width = 0, height = 0;
};

// small16's four frames (1024 x 1024, GRBG, R = 13).
inline const std::vector<SampleFrame> &small16_frames() {
  static std::vector<SampleFrame> frames;
  if (frames.empty())
    for (const char *name : {"000000", "000001", "000002", "000003"}) {
      mrt::tools::GrayImage img;
      std::string err;
      INFO(err);
      REQUIRE(mrt::tools::read_pgm(testdata("small16/") + name + ".pgm", img, err));
      frames.push_back({img.pixels, img.width, img.height});
    }
  return frames;
}

inline mrt_params small16_params() {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 1024;
  p.height = 1024;
  p.bayer = MRT_BAYER_GRBG;
  p.radius_px = 13;
  return p;
}

// Two pose lists are the same when every field is the same bit for bit.
inline void require_same_poses(const std::vector<mrt_pose> &a, const std::vector<mrt_pose> &b) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    INFO("pose " << i << ": " << a[i].x << "," << a[i].y << " id " << a[i].id << " vs " << b[i].x << "," << b[i].y
                 << " id " << b[i].id);
    CHECK(std::memcmp(&a[i], &b[i], sizeof(mrt_pose)) == 0);
  }
}

}  // namespace mrt_test
