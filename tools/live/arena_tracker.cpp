#include "arena_tracker.hpp"

#include <cstring>

namespace mrt::live {
namespace {

std::string mrt_error(const std::string& what, mrt_status s) {
  std::string e = what + ": " + mrt_status_string(s);
  const char* detail = mrt_last_error();
  if (detail && *detail) e += ": " + std::string(detail);
  return e;
}

}  // namespace

ArenaTracker::~ArenaTracker() {
  if (tracker_) mrt_tracker_destroy(tracker_);
  if (context_) mrt_context_destroy(context_);
}

const char* ArenaTracker::device_name() const {
  return context_ ? mrt_context_device_name(context_) : "";
}

bool ArenaTracker::open(const std::string& device, mrt_params params, int columns, int rows,
                        int tile_width, int tile_height, const mrt_rig_calibration* rig,
                        std::string& error) {
  columns_ = columns;
  rows_ = rows;
  tile_w_ = tile_width;
  tile_h_ = tile_height;
  params.width = columns * tile_width;
  params.height = rows * tile_height;
  params.stride = params.width;
  params_ = params;
  mrt_status s = mrt_context_create(device.empty() ? nullptr : device.c_str(), &context_);
  if (s != MRT_SUCCESS)
    return error = mrt_error("cannot open OpenCL device '" +
                                 (device.empty() ? std::string("default") : device) + "'",
                             s),
           false;
  s = mrt_tracker_create(context_, &params_, &tracker_);
  if (s != MRT_SUCCESS)
    return error = mrt_error("cannot create a tracker for " + std::to_string(params_.width) +
                                 " x " + std::to_string(params_.height) + " arena frames",
                             s),
           false;
  if (rig) {
    s = mrt_tracker_set_calibration(tracker_, rig);
    if (s != MRT_SUCCESS) return error = mrt_error("the library refused the rig calibration", s), false;
    calibrated_ = true;
  }
  if (merges()) merged_.assign(static_cast<size_t>(params_.width) * params_.height, 0);
  return true;
}

bool ArenaTracker::track(const std::vector<const uint8_t*>& tiles, std::vector<mrt_pose>& poses,
                         mrt_frame_info& info, mrt_timings& timings, std::string& error) {
  const size_t tile_bytes = static_cast<size_t>(tile_w_) * tile_h_;
  if (merges()) {
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < columns_; ++c)
        for (int y = 0; y < tile_h_; ++y)
          std::memcpy(&merged_[(static_cast<size_t>(r) * tile_h_ + y) * params_.width +
                               static_cast<size_t>(c) * tile_w_],
                      tiles[r * columns_ + c] + static_cast<size_t>(y) * tile_w_, tile_w_);
  }
  poses.assign(static_cast<size_t>(params_.max_robots), mrt_pose{});
  for (int attempt = 0; attempt < 2; ++attempt) {
    size_t count = 0;
    mrt_status s;
    if (calibrated_) {
      const std::vector<size_t> sizes(tiles.size(), tile_bytes);
      s = mrt_track_cameras(tracker_, tiles.data(), nullptr, sizes.data(), tiles.size(), poses.data(), poses.size(),
                            &count, &info);
    } else if (columns_ == 2 && rows_ == 2) {
      const uint8_t* four[4] = {tiles[0], tiles[1], tiles[2], tiles[3]};
      s = mrt_track_tiles(tracker_, four, tile_w_, tile_bytes, poses.data(), poses.size(), &count,
                          &info);
    } else if (columns_ == 1 && rows_ == 1) {
      s = mrt_track_frame(tracker_, tiles[0], tile_bytes, poses.data(), poses.size(), &count,
                          &info);
    } else {
      s = mrt_track_frame(tracker_, merged_.data(), merged_.size(), poses.data(), poses.size(),
                          &count, &info);
    }
    if (s == MRT_SUCCESS) {
      poses.resize(count);
      mrt_tracker_timings(tracker_, &timings);
      return true;
    }
    if (s == MRT_CAPACITY_TOO_SMALL && attempt == 0) {
      poses.resize(count);
      continue;
    }
    error = mrt_error("tracking failed", s);
    return false;
  }
  error = "tracking failed: the robot count kept growing";
  return false;
}

}  // namespace mrt::live
