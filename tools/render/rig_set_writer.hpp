// mrt-render's rig mode (issue 12): a folder laid out as
// shared/testdata/rig4 — rig.yaml (the true calibration, rig_file),
// truth/NAME.json (field truth), camK/NAME.pgm + camK/NAME.json (each
// camera's raw Bayer frame and pixel truth) — and, when asked, chessboard
// images through the same cameras: chessboard/camK/NAME.pgm with
// chessboard/camK/poses.json (board size and each image's true board pose).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "chessboard_scene.hpp"
#include "common/rig_file.hpp"
#include "rig_layout.hpp"
#include "sensor_mosaic.hpp"

namespace mrt::render {

struct RigSetSpec {
  RigSpec rig;                                   // the rig to make, unless `calibration` is given
  std::optional<mrt::tools::RigCalibration> calibration;  // render through this rig instead
  int robots = 64;
  long frames = 1;
  SensorSpec sensor;
  uint64_t seed = 1;
  int board_poses = 0;  // chessboard images per camera; 0 = none
  ChessboardSpec board;
};

// Writes the set into `dir` (which must exist). Throws std::invalid_argument
// for a bad spec and std::runtime_error for a file that cannot be written.
// Returns a one-line summary (robots per camera, in overlaps, in no camera).
std::string write_rig_set(const RigSetSpec& spec, const std::string& dir);

}  // namespace mrt::render
