// A calibrated camera rig over a field (issue 12): cols x rows cameras
// looking down on a field, each aimed at its cell's centre, overlapping its
// neighbours by overlap_mm on the marker plane, tilted and turned a little
// (seeded), with OpenCV's radial distortion. The true calibration the
// renderer's rig scenes are rendered through (rig_scene.hpp) and written to
// rig.yaml.
#pragma once

#include <cstdint>

#include "common/rig_file.hpp"

namespace mrt::render {

struct RigSpec {
  int cols = 2, rows = 2;              // cameras across x and y; camera 0 is top-left (-x, +y)
  int width = 1024, height = 1024;     // each camera's image, px
  double field_x_mm = 6000, field_y_mm = 6000;
  double overlap_mm = 1000;            // neighbours' shared strip on the marker plane
  double tilt_deg = 3;                 // each camera leans 0.5..1 x this, in a seeded direction
  double k1 = -0.17, k2 = 0.03;        // every camera's radial distortion
  double camera_height_mm = 3300;      // camera centres above the floor
  double marker_height_mm = 100, marker_radius_mm = 50;
  uint64_t seed = 1;
};

// The rig's true calibration; camera k (id k) is row k / cols, column
// k % cols. Throws std::invalid_argument naming the bad field (a lens that
// folds over within the image included).
mrt::tools::RigCalibration make_rig(const RigSpec& spec);

}  // namespace mrt::render
