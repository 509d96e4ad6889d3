// Robots in one camera's raw Bayer frame, found by libmrt through its C API
// (mrt_track_frame), for mrt-calibrate's known-robot extrinsics.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/pgm_io.hpp"
#include "mrt/mrt.h"

namespace mrt::calibrate {

struct FoundRobot {
  int id = MRT_ID_UNKNOWN;
  cv::Point2d pixel;  // ring centre in the image
  double radius = 0;  // fitted ring radius, px
};

struct FinderSpec {
  std::string device = "pocl";  // mrt_context_create's spec
  mrt_bayer bayer = MRT_BAYER_GRBG;
  float radius_px = 13;         // the expected ring radius
  float radius_low = 0.75f, radius_high = 1.25f;  // rings reported within these multiples of it
  bool blue_rings = false;      // look for blue rings (IDs 64..127) too
};

// False with `error` (the library's status and message) when the device,
// the parameters or the frame are refused.
bool find_robots(const mrt::tools::GrayImage& frame, const FinderSpec& spec, std::vector<FoundRobot>& out,
                 std::string& error);

}  // namespace mrt::calibrate
