// --track: each frame's poses through the library's multi-robot filter
// (mrt_filter_*), in frame order, at the frame's time, giving
// FrameResult::tracks. mrt-replay times frames by frame / fps (image folders
// and videos carry no capture clock); mrt-live by their capture time.
#pragma once

#include <string>

#include "frame_result.hpp"
#include "mrt/mrt.h"

namespace mrt::replay {

class TrackStage {
 public:
  TrackStage() = default;
  TrackStage(const TrackStage &) = delete;
  TrackStage &operator=(const TrackStage &) = delete;
  ~TrackStage();

  bool open(const mrt_filter_params &params, std::string &error);
  // Filters r.poses at timestamp_s (after the last frame's) and fills r.tracks.
  bool add(FrameResult &r, double timestamp_s, std::string &error);

 private:
  mrt_filter *filter_ = nullptr;
};

}  // namespace mrt::replay
