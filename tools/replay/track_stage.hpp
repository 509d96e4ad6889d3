// --track: each frame's poses through the library's multi-robot filter
// (mrt_filter_*), in frame order, at the frame's time (frame / fps: image
// folders and videos carry no capture clock), giving FrameResult::tracks.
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

  bool open(const mrt_filter_params &params, double fps, std::string &error);
  // Filters r.poses at r.frame / fps and fills r.tracks.
  bool add(FrameResult &r, std::string &error);

 private:
  mrt_filter *filter_ = nullptr;
  double fps_ = 30;
};

}  // namespace mrt::replay
