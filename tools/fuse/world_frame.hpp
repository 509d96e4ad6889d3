// Several cameras' detection frames, sent by several hosts without a common
// trigger, gathered into world frames (one instant of the whole field) and
// merged so that a robot seen by two overlapping cameras is one detection:
// the core of mrt-fuse.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "detection_receiver.hpp"

namespace mrt::fuse {

struct WorldFrame {
  double t_capture = 0;              // mean of its camera frames' t_capture, s
  std::vector<CameraFrame> cameras;  // one frame per camera, at most
};

// Frames of one instant: camera frames whose t_capture lies within
// `tolerance` of the open world frame's first one, one per camera. A world
// frame closes when every expected camera has reported, when a frame of a
// camera it already holds arrives, or when a later frame starts the next
// instant. The tolerance, unless fixed, is half the cameras' measured frame
// period (the median interval between a camera's frames), so hosts whose
// clocks or triggers are offset by up to half a frame still pair.
class WorldFrameAssembler {
 public:
  // fixed_tolerance_s <= 0: measured; expected_cameras 0: the cameras seen
  // in the last second.
  WorldFrameAssembler(double fixed_tolerance_s, size_t expected_cameras);

  // The world frames this frame completes (0, 1 or 2), oldest first. A frame
  // older than the last closed world frame (it arrived too late) is dropped
  // and counted.
  std::vector<WorldFrame> add(CameraFrame frame);
  // Closes the open world frame (a receive timeout, the end of the input).
  std::optional<WorldFrame> flush();

  double tolerance_s() const;
  uint64_t late_frames() const { return late_; }

 private:
  std::optional<WorldFrame> close_open();
  size_t expected() const;

  double fixed_tolerance_s_;
  size_t expected_cameras_;
  std::optional<WorldFrame> open_;
  double first_t_ = 0;               // t_capture of the open world frame's first camera frame
  std::optional<double> last_closed_t_;
  std::map<uint32_t, double> last_t_;            // per camera: its last frame's t_capture
  std::map<uint32_t, std::deque<double>> intervals_;  // per camera: recent frame intervals
  uint64_t late_ = 0;
};

struct MergeConfig {
  // Two cameras' robots closer than this are one robot: 0.5 marker radius
  // (MARKER.md's match distance) of a 50 mm marker.
  double merge_radius_mm = 25;
};

struct MergedFrame {
  std::vector<mrt_pose> robots;  // field frame, mm
  size_t merged = 0;             // detections folded into another camera's (duplicates removed)
};

// One detection per robot: a robot seen by several cameras (same colour,
// closer than merge_radius_mm, IDs equal or one unknown, each camera at most
// once) becomes one, its position and heading the confidence-weighted means,
// its ID the one read, its confidence the best.
MergedFrame merge_cameras(const WorldFrame& frame, const MergeConfig& config);

}  // namespace mrt::fuse
