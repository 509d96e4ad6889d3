// One frame's pose, as the filter needs it (src/api/filter.cpp converts
// the C API's mrt_pose).
#pragma once

namespace mrt::track {

struct Measurement {
  double x, y;
  double heading;  // NaN: none (position only)
  int id;          // -1: unknown
  int color;       // 0 red, 1 blue
  double confidence;
};

}  // namespace mrt::track
