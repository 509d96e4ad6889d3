// The multi-robot filter's parameters for poses in field millimetres (a
// calibrated rig's field poses, SSL detections): the library's defaults are
// in pixels of the nominal marker, 260 px per metre (R = 13 px for a 10 cm
// marker), so the lengths scale by 1000 / 260 mm per px. Used by mrt-replay
// --calibration --track and mrt-fuse.
#pragma once

#include "mrt/mrt.h"

namespace mrt::tools {

inline constexpr double kMmPerDefaultFilterPx = 1000.0 / 260.0;

inline mrt_filter_params field_filter_defaults() {
  mrt_filter_params p;
  mrt_filter_params_default(&p);
  p.max_speed *= kMmPerDefaultFilterPx;
  p.max_acceleration *= kMmPerDefaultFilterPx;
  p.position_noise *= kMmPerDefaultFilterPx;
  p.acceleration_noise *= kMmPerDefaultFilterPx;
  return p;
}

}  // namespace mrt::tools
