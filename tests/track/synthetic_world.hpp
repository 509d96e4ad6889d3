// Known trajectories of 64 robots on a 2048 x 2048 px arena (R = 13 px,
// 260 px/m), for the filter's tests and benchmark:
//  - 40 on five concentric lanes of a stadium circuit, 26 px (2 R) apart,
//    adjacent lanes driving opposite ways, so robots pass each other
//    touching at up to 1000 px/s closing speed; up to 514 px/s (2 m/s),
//    lateral acceleration up to 780 px/s^2 in the bends;
//  - 8 in touching pairs, side by side on concentric circles (300 and
//    352 px/s, 2 rad/s);
//  - 8 on small circles (turning all the time) and 8 driving back and forth
//    along a line (stopping and reversing, 810 px/s^2).
// A world can be tiled (tiles_x x tiles_y copies, 2048 px apart) for more
// robots. Velocities and angular rates are the exact time derivatives
// (central differences of the closed-form positions).
#pragma once

#include <vector>

namespace mrt::track::testing {

struct RobotTruth {
  int index;  // 0 .. robots-1
  double x, y, heading, vx, vy, omega;
};

class SyntheticWorld {
 public:
  static constexpr int kRobotsPerTile = 64;
  static constexpr double kTileSidePx = 2048;

  explicit SyntheticWorld(int tiles_x = 1, int tiles_y = 1);
  int robots() const { return kRobotsPerTile * tiles_x_ * tiles_y_; }
  // Every robot at time t (seconds).
  std::vector<RobotTruth> at(double t) const;
  // The indices of the robots on the stadium circuit (the fastest).
  static bool on_circuit(int index_in_tile) { return index_in_tile < 40; }

 private:
  // Position and heading of robot k of a tile at t (tile origin at 0, 0).
  void place(int k, double t, double &x, double &y, double &heading) const;
  int tiles_x_, tiles_y_;
};

}  // namespace mrt::track::testing
