// The device half of the tracker: mosaic upload, then segment -> Sobel ->
// CSW or CHT -> compaction on one in-order queue, and the candidate list back.
#pragma once

#include <cstdint>
#include <vector>

#include "cl/cl_handles.hpp"
#include "cl/runtime.hpp"
#include "cl/typed_kernel.hpp"
#include "decode/clustering.hpp"
#include "detect/detection_config.hpp"
#include "detect/frame_detector.hpp"

namespace mrt::detect {

// How many candidate-list entries enqueue_run reads back before it knows
// how many there are: the frame's count comes back in the same batch, so a
// guess that covers it saves a second wait on the queue (and, on a queue
// the caller shares, a wait behind whatever was enqueued after the frame).
struct ReadbackPolicy {
  uint32_t first_guess = 4096;  // entries read on a tracker's first frame
  uint32_t margin_factor = 2;   // later: this many times the last frame's count,
  uint32_t margin_entries = 1024;  // plus this many
};

class DetectionPipeline : public FrameDetector {
 public:
  DetectionPipeline(const cl::Runtime &rt, const DetectionConfig &cfg);
  // Waits for what it enqueued: the gains upload and a run's readbacks use
  // host memory it owns (found by fuzz_track: a tracker made and destroyed
  // at once freed the gains table under PoCL's copy of it).
  ~DetectionPipeline() override;

  // Hands one frame (height rows of `stride` bytes, `size` readable bytes)
  // to the device: copied into the device mosaic, or read in place where the
  // device shares host memory. The frame must stay valid until run() returns.
  void upload_frame(const uint8_t *frame, size_t stride, size_t size) override;
  // Copies four 2 x 2 camera tiles straight into their quadrants.
  void upload_tiles(const uint8_t *const tiles[4], size_t tile_stride) override;
  // Copies the gains table to the device (a few bytes) and binds its grid.
  void set_white_balance(const decode::WhiteBalance &wb) override;
  // Runs the kernels on the uploaded mosaic. `total` is the number of
  // candidates found, which exceeds out.size() when the list saturated.
  void run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) override;
  // The kernels, the count's readback and a readback of as many list
  // entries as the last frames found (ReadbackPolicy), without waiting:
  // one sync at finish_run, and none of it behind a later frame's kernels
  // on a queue the caller shares.
  void enqueue_run() override;
  void finish_run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) override;

  const DetectionConfig &config() const override { return cfg_; }
  cl_command_queue queue() const override { return queue_.get(); }
  // Device buffers, for tests and tools that look at intermediate images.
  cl_mem mask_buffer() const { return mask_.get(); }
  cl_mem edge_buffer() const { return edges_.get(); }
  cl_mem score_buffer() const { return scores_.get(); }

 private:
  void enqueue_2d(cl_kernel k, size_t w, size_t h, cl::Event &ev);
  // Each kernel's arguments from cfg_ and the buffers, by name; the mosaic
  // and its stride change per frame (set_segment_source).
  void bind_segment();
  void bind_sobel();
  void bind_cht();
  void bind_csw();
  void bind_compact();
  // The frame segment_colors reads: the mosaic and its row stride, which
  // always change together.
  void set_segment_source(const cl::Buffer &mosaic, cl_int stride);
  // Points the segment kernel back at the device mosaic after a zero-copy frame.
  void use_device_mosaic();
  // Waits for the gains table's last write (it reads wb_table_), if any.
  void wait_for_gains_upload();

  const cl::Runtime &rt_;
  DetectionConfig cfg_;
  cl::Queue queue_;
  cl::TypedKernel<cl::SegmentColorsArg> segment_;
  cl::TypedKernel<cl::SobelEdgesArg> sobel_;
  cl::TypedKernel<cl::ChtVotesArg> cht_;  // only the configured detector's
  cl::TypedKernel<cl::CswVotesArg> csw_;  // votes kernel is made
  cl::TypedKernel<cl::CompactCandidatesArg> compact_;
  cl::Buffer host_frame_;  // the caller's frame, zero-copy, during one call
  cl::Buffer mosaic_, mask_, edges_, scores_, offsets_, counter_, list_;
  cl::Buffer mask_blocks_, edge_blocks_, score_blocks_;  // one byte per kernel block: any pixel set
  cl::Buffer wb_gains_;  // packed per-region gains (decode::WhiteBalance::packed)
  size_t wb_regions_ = 0;
  int max_offset_ = 0;
  cl::Event upload_ev_[4];
  int upload_events_ = 0;
  std::vector<cl_uint2> staging_;
  // The gains table as last uploaded (empty: none in wb_gains_ yet): its
  // write does not block, so the table lives here until the next upload
  // waits for that write; a frame whose gains equal it uploads nothing.
  std::vector<uint32_t> wb_table_;
  cl::Event wb_write_ev_;
  // Between enqueue_run and finish_run: the commands' events, the count
  // the device writes and how many list entries are being read.
  struct PendingRun {
    cl::Event segment, sobel, vote, zero, compact, count, list;
    cl_uint found = 0;
    uint32_t list_read = 0;
    bool active = false;
  };
  PendingRun pending_;
  ReadbackPolicy readback_;
  uint32_t list_guess_ = 0;
};

}  // namespace mrt::detect
