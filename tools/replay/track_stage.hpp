// --track: each frame's poses through the library's multi-robot filter
// (mrt_filter_*), in frame order, at the frame's time, giving
// FrameResult::tracks. mrt-replay times frames by frame / fps (image folders
// and videos carry no capture clock); mrt-live by their capture time.
#pragma once

#include <string>
#include <vector>

#include "frame_result.hpp"
#include "mrt/mrt.h"

namespace mrt::replay {

class TrackStage {
 public:
  TrackStage() = default;
  TrackStage(const TrackStage &) = delete;
  TrackStage &operator=(const TrackStage &) = delete;
  ~TrackStage();

  // field_units: filter the poses' field pose (field_x, field_y,
  // field_heading: a calibrated rig's, whose pixels belong to several
  // cameras) instead of their pixels; params are then in mm.
  bool open(const mrt_filter_params &params, bool field_units, std::string &error);
  // Filters r.poses at timestamp_s and fills r.tracks. A time not after
  // the last frame's (two arena frames whose newest tiles were captured at
  // the same instant) is taken 1 us after it: the filter needs increasing
  // times.
  bool add(FrameResult &r, double timestamp_s, std::string &error);

 private:
  static constexpr double kTimeStepS = 1e-6;
  mrt_filter *filter_ = nullptr;
  bool field_units_ = false;
  std::vector<mrt_pose> field_poses_;  // the frame's poses moved to the field frame
  bool started_ = false;
  double last_s_ = 0;
};

}  // namespace mrt::replay
