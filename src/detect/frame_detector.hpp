// The device half of a tracker, as mrt_tracker uses it: a frame (or four
// tiles) goes up, the kernels run, the candidate list comes back. Two forms:
// DetectionPipeline (the NDRange kernels, GPUs and CPUs) and
// StreamDetectionPipeline (the single work-item streaming form: Intel FPGAs,
// and its emulation over buffers on PoCL). make_frame_detector picks the one
// that the context's program holds.
#pragma once

#include <CL/cl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "cl/cl_handles.hpp"
#include "cl/runtime.hpp"
#include "decode/clustering.hpp"
#include "decode/white_balance.hpp"
#include "detect/detection_config.hpp"

namespace mrt::detect {

// One centre candidate in detection-grid pixels, as the kernels write it
// (x | y << 16, score | colour << 8): the clustering's own input type, so no
// copy stands between the two.
using RawCandidate = decode::Candidate;

// Per-stage device times of one frame, from profiling events (0 where a
// form has no such stage of its own).
struct DeviceTimes {
  double upload_ms = 0, segment_ms = 0, sobel_ms = 0, detect_ms = 0, compact_ms = 0, readback_ms = 0;
};

class FrameDetector {
 public:
  virtual ~FrameDetector() = default;

  // Hands one frame (height rows of `stride` bytes, `size` readable bytes)
  // to the device. The frame must stay valid until run() returns.
  virtual void upload_frame(const uint8_t *frame, size_t stride, size_t size) = 0;
  // Copies four 2 x 2 camera tiles straight into their quadrants.
  virtual void upload_tiles(const uint8_t *const tiles[4], size_t tile_stride) = 0;
  // The per-region gains the next run() segments with (until set again;
  // gains 1 at first). The streaming form segments unbalanced: its
  // pipeline takes no per-region table (the decoder still balances).
  virtual void set_white_balance(const decode::WhiteBalance &wb) { (void)wb; }
  // Runs the kernels on the uploaded mosaic. `total` is the number of
  // candidates found, which exceeds out.size() (at most
  // config().max_candidates) when the list saturated.
  virtual void run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) = 0;
  // run() in two halves, for mrt_tracker_submit / mrt_tracker_collect:
  // enqueue_run() starts the kernels and the candidates' readback and
  // returns without waiting; finish_run() waits for them and hands the
  // candidates back. A form that cannot split its run starts nothing in
  // enqueue_run() and runs it whole in finish_run() (the streaming form,
  // whose one pipeline trackers take turns on under a lock held by run()).
  virtual void enqueue_run() {}
  virtual void finish_run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) {
    run(out, total, times);
  }

  virtual const DetectionConfig &config() const = 0;
  // The queue that reads the caller's frame: clFinish on it ends every use
  // of that frame.
  virtual cl_command_queue queue() const = 0;
};

// Enqueues the copies of four 2 x 2 camera tiles (tile_stride bytes a row)
// into their quadrants of a width x height device mosaic, one event each.
void enqueue_tile_upload(cl_command_queue queue, cl_mem mosaic, int width, int height,
                         const uint8_t *const tiles[4], size_t tile_stride, cl::Event events[4]);

// The streaming pipeline when rt's program holds the streaming kernels (a
// program binary built with the streaming form's -D values), else the
// NDRange pipeline. Throws ClError(CL_INVALID_BINARY), naming the binary's
// value and cfg's, when the streaming form was built for other compile-time
// sizes than cfg needs.
std::unique_ptr<FrameDetector> make_frame_detector(const cl::Runtime &rt, const DetectionConfig &cfg);

}  // namespace mrt::detect
