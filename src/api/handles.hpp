// What the opaque handles of mrt.h hold. Internal: never in a public header.
#pragma once

#include <deque>
#include <memory>
#include <vector>

#include "api/submitted_frame.hpp"

#include "cl/runtime.hpp"
#include "decode/pose_decoder.hpp"
#include "decode/white_balance.hpp"
#include "decode/worker_pool.hpp"
#include "detect/frame_detector.hpp"
#include "mrt/mrt.h"

namespace mrt {
struct CalibratedRig;  // api/calibrated_rig.hpp
}

// The handle only: the runtime is shared with every tracker made from it,
// so mrt_context_destroy before mrt_tracker_destroy leaves the trackers a
// live device, queue and program.
struct mrt_context {
  std::shared_ptr<mrt::cl::Runtime> runtime;
};

struct mrt_tracker {
  // Declared first, so destroyed last: the pipeline below holds references
  // into the runtime.
  std::shared_ptr<mrt::cl::Runtime> runtime;
  // The caller's params as read through params.struct_size (fields past it
  // at their defaults), stride resolved.
  mrt_params params{};
  // The NDRange or the streaming form, as the context's program holds them.
  std::unique_ptr<mrt::detect::FrameDetector> pipeline;
  mrt::decode::DecoderConfig decoder{};
  float link_distance = 0;
  // Shared by a calibrated tracker with its cameras' trackers, which
  // decode one at a time on the caller's thread (mrt_track_cameras): one
  // set of decode threads for the rig, not one per camera.
  std::shared_ptr<mrt::decode::WorkerPool> decode_pool;
  mrt_timings timings{};
  bool has_timings = false;
  // Reused from call to call so that steady-state tracking does not allocate.
  std::vector<mrt::detect::RawCandidate> raw;
  // The last call's rejected clusters (mrt_tracker_rejections).
  std::vector<mrt_rejection> rejections;
  // radius_px was 0 and no frame has shown rings to measure it from yet:
  // pipeline and decoder wait for it.
  bool radius_unknown = false;
  // The current frame's per-region gains (all 1 with params.white_balance
  // off); the device pipeline and the decoder read the frame through them.
  mrt::decode::WhiteBalance white_balance;
  // mrt_tracker_warm_up's blank frame, which a device that reads host
  // memory in place still points at until the next frame is uploaded.
  std::vector<uint8_t> warm_up_frame;
  // Submitted frames not yet collected, oldest first (at most
  // MRT_PIPELINE_DEPTH), and finished ones kept for their buffers.
  std::deque<std::unique_ptr<mrt::SubmittedFrame>> in_flight;
  std::vector<std::unique_ptr<mrt::SubmittedFrame>> spare_frames;
  // The detector of a frame submitted while `pipeline` still runs the one
  // before it: each has its own buffers (and, unless the context shares the
  // caller's queue, its own queue). Made at the first such submit.
  std::unique_ptr<mrt::detect::FrameDetector> second_pipeline;
  // mrt_track_frame_cl's host copy of the caller's cl_mem frame (the
  // decoder reads the frame on the host), and the queue that reads it.
  std::vector<uint8_t> cl_frame_copy;
  mrt::cl::Queue transfer_queue;

  mrt_tracker() = default;
  mrt_tracker(const mrt_tracker &) = delete;
  mrt_tracker &operator=(const mrt_tracker &) = delete;
  // Waits for the device work of frames still in flight before their
  // buffers go (tracker.cpp).
  ~mrt_tracker();

  // The rig of mrt_tracker_set_calibration (null without one): each camera's
  // field model and tracker, for mrt_track_cameras.
  std::shared_ptr<mrt::CalibratedRig> rig;
};
