// mrt-calibrate's thresholds, named once (issue 12).
#pragma once

namespace mrt::calibrate {

struct CalibrateConfig {
  int min_board_views = 3;        // chessboard images with the board found, for calibrateCamera
  int coverage_grid = 3;          // the image split 3 x 3 for the coverage warning
  double min_cell_share = 0.02;   // a grid cell with fewer than 2 % of all corners is poorly covered
  int subpix_window = 5;          // cornerSubPix half window, px
  int min_known_points = 4;       // robots or floor points for solvePnP on a plane
  double robot_radius_low = 0.75, robot_radius_high = 1.25;  // rings found 0.75..1.25 x the expected radius
};

inline constexpr CalibrateConfig kCalibrateConfig{};

}  // namespace mrt::calibrate
