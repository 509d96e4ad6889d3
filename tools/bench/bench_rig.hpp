// The calibrated rig mrt-bench times its frames through (--calibrated):
// a set's frame cut into a 2 x 2 grid of cameras, each an ideal pinhole
// straight above its quadrant, so the same pixels go through
// mrt_track_cameras (four views, lens inverse, ray to the markers' plane,
// overlap fusion) and through mrt_track_frame (one uncalibrated frame), and
// the two frame rates compare the calibrated path's whole cost.
#pragma once

#include <vector>

#include "mrt/mrt.h"

namespace mrt::bench {

// Not copyable: rig.cameras points into cameras (a move keeps the buffer).
struct QuadrantRig {
  QuadrantRig() = default;
  QuadrantRig(QuadrantRig&&) = default;
  QuadrantRig(const QuadrantRig&) = delete;
  QuadrantRig& operator=(const QuadrantRig&) = delete;
  int tile_width = 0, tile_height = 0;   // px of each camera's image: half the frame's
  double mm_per_px = 0;                  // on the markers' plane
  std::vector<mrt_camera_calibration> cameras;  // camera i: quadrant (i % 2, i / 2)
  mrt_rig_calibration rig{};                    // points into cameras
};

// For a width x height frame (each half even) with rings of radius_px.
// The rig's cameras look straight down from (mm_per_px x focal length)
// above the markers' plane; image x runs along field +x, image y along -y.
QuadrantRig quadrant_rig(int width, int height, double radius_px);

}  // namespace mrt::bench
