#include "synthetic_world.hpp"

#include <cmath>

namespace mrt::track::testing {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The stadium circuit: straights of 2 x kHalfStraight, bends of kBend
// radius, centred on the tile; lanes at kLaneOffsets from its centreline.
constexpr double kCentre = 1024, kHalfStraight = 300, kBend = 400;
constexpr double kLaneOffsets[5] = {-52, -26, 0, 26, 52};
// Signed centreline speed of each lane (px/s): adjacent lanes run opposite.
constexpr double kLaneSpeeds[5] = {480, -400, 460, -380, 455};
constexpr int kPerLane = 8;

double circuit_length() { return 4 * kHalfStraight + 2 * kPi * kBend; }

// Point and unit direction of the centreline at arc length s.
void centreline(double s, double &x, double &y, double &dx, double &dy) {
  const double straight = 2 * kHalfStraight, bend = kPi * kBend;
  s = std::fmod(s, circuit_length());
  if (s < 0) s += circuit_length();
  if (s < straight) {  // bottom, driving +x
    x = kCentre - kHalfStraight + s, y = kCentre + kBend, dx = 1, dy = 0;
  } else if (s < straight + bend) {  // right bend
    const double th = kPi / 2 - (s - straight) / kBend;
    x = kCentre + kHalfStraight + kBend * std::cos(th), y = kCentre + kBend * std::sin(th);
    dx = std::sin(th), dy = -std::cos(th);
  } else if (s < 2 * straight + bend) {  // top, driving -x
    x = kCentre + kHalfStraight - (s - straight - bend), y = kCentre - kBend, dx = -1, dy = 0;
  } else {  // left bend
    const double th = -kPi / 2 - (s - 2 * straight - bend) / kBend;
    x = kCentre - kHalfStraight + kBend * std::cos(th), y = kCentre + kBend * std::sin(th);
    dx = std::sin(th), dy = -std::cos(th);
  }
}

}  // namespace

SyntheticWorld::SyntheticWorld(int tiles_x, int tiles_y) : tiles_x_(tiles_x), tiles_y_(tiles_y) {}

void SyntheticWorld::place(int k, double t, double &x, double &y, double &heading) const {
  if (k < 40) {  // the circuit
    const int lane = k / kPerLane, slot = k % kPerLane;
    const double s0 = circuit_length() * (slot + 0.2 * lane) / kPerLane;
    double cx, cy, dx, dy;
    centreline(s0 + kLaneSpeeds[lane] * t, cx, cy, dx, dy);
    // The outward normal of a direction (dx, dy) in image coordinates.
    x = cx - dy * kLaneOffsets[lane];
    y = cy + dx * kLaneOffsets[lane];
    heading = kLaneSpeeds[lane] > 0 ? std::atan2(dy, dx) : std::atan2(-dy, -dx);
    return;
  }
  if (k < 48) {  // touching pairs on concentric circles, 2 R apart
    const int pair = (k - 40) / 2, member = (k - 40) % 2;
    const double r = 150 + 26 * member, w = (pair % 2 ? -2.0 : 2.0);
    const double phase = w * t + pair;
    x = 256 + 512 * pair + r * std::cos(phase);
    y = 280 + r * std::sin(phase);
    heading = std::atan2(w * std::cos(phase), -w * std::sin(phase));
    return;
  }
  const int j = k - 48, column = j % 8, row = j / 8;
  const double cx = 128 + 256 * column, cy = 1640 + 260 * row;
  if (row == 0) {  // small circles, both ways
    const double r = 70 + 10 * (column % 3), speed = 150 + 15 * column, w = (column % 2 ? -1 : 1) * speed / r;
    const double phase = w * t + column;
    x = cx + r * std::cos(phase);
    y = cy + r * std::sin(phase);
    heading = std::atan2(w * std::cos(phase), -w * std::sin(phase));
  } else {  // back and forth along a line, facing one way: stops and reverses
    const double w = 2.0 + 0.15 * column, along = 90 * std::sin(w * t + column);
    heading = -kPi / 2 + column * kPi / 8;
    x = cx + along * std::cos(heading);
    y = cy + along * std::sin(heading);
  }
}

std::vector<RobotTruth> SyntheticWorld::at(double t) const {
  constexpr double h = 1e-5;  // central differences: errors of order h^2
  std::vector<RobotTruth> out;
  out.reserve(size_t(robots()));
  for (int ty = 0; ty < tiles_y_; ++ty)
    for (int tx = 0; tx < tiles_x_; ++tx)
      for (int k = 0; k < kRobotsPerTile; ++k) {
        RobotTruth r{};
        r.index = (ty * tiles_x_ + tx) * kRobotsPerTile + k;
        double x0, y0, h0, x1, y1, h1;
        place(k, t, r.x, r.y, r.heading);
        place(k, t - h, x0, y0, h0);
        place(k, t + h, x1, y1, h1);
        r.vx = (x1 - x0) / (2 * h);
        r.vy = (y1 - y0) / (2 * h);
        r.omega = std::remainder(h1 - h0, 2 * kPi) / (2 * h);
        r.x += kTileSidePx * tx;
        r.y += kTileSidePx * ty;
        out.push_back(r);
      }
  return out;
}

}  // namespace mrt::track::testing
