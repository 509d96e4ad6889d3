// One tracked frame's outcome, and a frame between mrt_tracker_submit and
// mrt_tracker_collect: what a tracker holds for each frame in flight.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "decode/decode_all.hpp"
#include "decode/white_balance.hpp"
#include "detect/frame_detector.hpp"

namespace mrt {

// Everything a tracking call reports from one frame (poses, info,
// rejections, timings), before it is written to the caller's structs.
struct FrameResult {
  decode::FrameDecode decoded;  // poses already cut to max_robots (flags says so)
  uint32_t candidates = 0;
  size_t clusters = 0;
  detect::DeviceTimes device;
  double cluster_ms = 0, decode_ms = 0;
  uint32_t flags = 0;           // MRT_FLAG_*
  bool radius_unknown = false;  // radius_px = 0 and the frame showed no ring: nothing tracked
};

// A submitted frame. Its pixels stay the caller's until its collect
// returns (the device and the decoder read them in place): a copy would
// cost a 2048² frame 0.4-1.4 ms of this machine's two cores' memory
// bandwidth, about what overlapping gains (README, "Submit and collect").
struct SubmittedFrame {
  const uint8_t *frame = nullptr;
  // Its own gains, measured at submit: the next frame's submit measures
  // that frame's before this one is decoded.
  decode::WhiteBalance white_balance;
  // The detector whose run is enqueued for it; nullptr once `result` holds
  // its outcome (decoded at collect, or tracked in full at submit).
  detect::FrameDetector *detector = nullptr;
  std::chrono::steady_clock::time_point submitted;
  FrameResult result;
};

}  // namespace mrt
