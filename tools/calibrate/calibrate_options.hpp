// mrt-calibrate's command line: the command word (intrinsics, extrinsics),
// then options from one table (tools/common/option_table.hpp), as every
// other tool reads its own; table-tested by tests/calibration.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "intrinsics_calibration.hpp"
#include "mrt/mrt.h"
#include "option_table.hpp"

namespace mrt::calibrate {

struct CalibrateOptions {
  std::string command;                // "intrinsics" or "extrinsics"
  std::string rig_path, out_path;     // --rig, --out (default: --rig)
  int camera = -1;                    // --camera ID
  BoardGeometry board;                // --board CxR, --square-mm S
  bool board_given = false, square_given = false;
  bool fit_k3 = false;                // --fit-k3
  mrt_bayer bayer = MRT_BAYER_GRBG;   // --bayer
  double marker_height_mm = NAN, marker_radius_mm = NAN, camera_height_mm = NAN;
  std::string robots_path, image_path, points_path;
  std::string device = "pocl";        // --device
  std::vector<std::string> images;    // intrinsics: the chessboard images and folders
  std::vector<std::string> given;     // the options given, by their names (for the command's checks)
};

// args excludes the program name and starts with the command word (or
// -h/--help/--version). kRun only with what the command needs; kError with
// one line in `error` naming the option, the command or what is missing.
tools::ParseOutcome parse_calibrate_options(const std::vector<std::string>& args, CalibrateOptions& out,
                                            std::string& error);
std::string calibrate_help_text();

}  // namespace mrt::calibrate
