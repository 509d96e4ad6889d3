// libmrt on the camera tiles: four tiles 2 x 2 go to mrt_track_tiles as they
// are; one camera is the whole arena; other layouts are copied into one
// arena frame first (the library's tile call is 2 x 2 only). With a rig
// calibration (--calibration) every camera is its own view, tracked by
// mrt_track_cameras into field poses.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::live {

class ArenaTracker {
 public:
  ArenaTracker() = default;
  ArenaTracker(const ArenaTracker&) = delete;
  ArenaTracker& operator=(const ArenaTracker&) = delete;
  ~ArenaTracker();

  // rig: the cameras' calibration, one per tile in tile order, or null.
  bool open(const std::string& device, mrt_params params, int columns, int rows, int tile_width,
            int tile_height, const mrt_rig_calibration* rig, std::string& error);
  // tiles: columns x rows pointers, row by row, each tile_width x tile_height.
  bool track(const std::vector<const uint8_t*>& tiles, std::vector<mrt_pose>& poses,
             mrt_frame_info& info, mrt_timings& timings, std::string& error);
  // The arena frame of the last track() for layouts other than 1x1 and 2x2.
  bool merges() const {
    return !calibrated_ && !(columns_ == 2 && rows_ == 2) && !(columns_ == 1 && rows_ == 1);
  }
  bool calibrated() const { return calibrated_; }
  const std::vector<uint8_t>& merged() const { return merged_; }
  int arena_width() const { return params_.width; }
  int arena_height() const { return params_.height; }
  const char* device_name() const;

 private:
  mrt_context* context_ = nullptr;
  mrt_tracker* tracker_ = nullptr;
  mrt_params params_{};
  int columns_ = 0, rows_ = 0, tile_w_ = 0, tile_h_ = 0;
  bool calibrated_ = false;
  std::vector<uint8_t> merged_;
};

}  // namespace mrt::live
