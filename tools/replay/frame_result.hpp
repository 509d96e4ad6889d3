// What tracking one frame gave: the poses and what the library said about
// the frame (flags, radius, rejected clusters). Every output stage reads it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::replay {

struct FrameResult {
  size_t frame = 0;
  std::string source;
  std::vector<mrt_pose> poses;
  uint32_t flags = 0;
  double total_ms = 0;
  mrt_frame_info info{};                  // counts per reject reason, radius tracked with
  std::vector<mrt_rejection> rejections;  // each rejected cluster (--explain, the summary)
  bool has_tracks = false;                // --track: the filter's tracks after this frame
  bool tracks_in_field = false;           // --calibration: tracks of the field poses, mm and mm/s
  std::vector<mrt_track> tracks;
};

}  // namespace mrt::replay
