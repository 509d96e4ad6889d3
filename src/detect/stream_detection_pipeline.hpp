// The device half of the tracker in the streaming (FPGA) form of the kernels
// (kernels/stream_pipeline.cl): single work-item stages, one horizontal band
// of the frame per parallel stream, each band with its own candidate list,
// merged here into the tracker's one list.
//
// Two forms of one program, told apart by the program itself:
//  - channels (an .aocx built by aoc): stream_segment, stream_sobel and
//    stream_csw are autorun kernels joined by channels; the host launches the
//    two ends, stream_read and stream_write, each on its own queue so that
//    they run at the same time, as an FPGA host does.
//  - emulated (-DMRT_STREAM_EMULATE=1, PoCL): channels are buffers, and the
//    stages run one after the other on one in-order queue (read, then per
//    band segment, Sobel, CSW, then write).
// The compile-time sizes (width, downscale, circle, votes, streams) come
// from the program's build options (its .mrtmeta record) and must match the
// tracker's configuration; the constructor refuses a mismatch.
#pragma once

#include <cstdint>
#include <vector>

#include "cl/cl_handles.hpp"
#include "cl/runtime.hpp"
#include "cl/stream_defines.hpp"
#include "cl/typed_kernel.hpp"
#include "detect/detection_config.hpp"
#include "detect/frame_detector.hpp"

namespace mrt::detect {

class StreamDetectionPipeline : public FrameDetector {
 public:
  enum class Form { Emulated, Channels };

  // Whether `program` holds the streaming form's host-launched kernels
  // (stream_read and stream_write, CL_PROGRAM_KERNEL_NAMES).
  static bool holds_stream_kernels(cl_program program);

  // rt's program must hold the streaming kernels. Throws
  // ClError(CL_INVALID_BINARY) naming both values when its compile-time
  // sizes do not fit cfg (cl::stream_mismatch), or when its build options
  // do not name them.
  StreamDetectionPipeline(const cl::Runtime &rt, const DetectionConfig &cfg);

  void upload_frame(const uint8_t *frame, size_t stride, size_t size) override;
  void upload_tiles(const uint8_t *const tiles[4], size_t tile_stride) override;
  // Every band's candidates, band after band, the first
  // cfg.max_candidates of them; `total` is the sum of the bands' counts
  // (over max_candidates when the list saturated, as for DetectionPipeline).
  void run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) override;

  const DetectionConfig &config() const override { return cfg_; }
  // The queue of the upload and stream_read.
  cl_command_queue queue() const override { return read_queue_.get(); }

  Form form() const { return form_; }
  int streams() const { return sizes_.bands; }
  const cl::StreamSizes &sizes() const { return sizes_; }
  // The rows of band b (cl::stream_band with the program's circle radius).
  cl::StreamBand band(int b) const;

  // For tests, after run(): each band's candidate count (may exceed
  // band_capacity()), the per-band lists (band b's at b * band_capacity()
  // entries of (x | y << 16, score | colour << 8)) and, in the emulated
  // form only, the stream buffers, one slot per band: mask and edges a
  // grid's bytes per band, scores a grid's uchar2 (colour 0, colour 1) per
  // band, each band's rows from its first (m0, e0, g0) on.
  const std::vector<uint32_t> &band_found() const { return found_; }
  uint32_t band_capacity() const { return cfg_.max_candidates; }
  cl_mem list_buffer() const { return list_.get(); }
  cl_mem mask_buffer() const { return mask_.get(); }
  cl_mem edge_buffer() const { return edges_.get(); }
  cl_mem score_buffer() const { return scores_.get(); }

 private:
  // The kernels' arguments from cfg_ and the buffers, by name.
  void bind_channel_ends();
  void bind_emulated_stages();
  void run_emulated(DeviceTimes &times);
  void run_channels(DeviceTimes &times);
  void task(cl_command_queue q, cl_kernel k, cl::Event &ev, const char *what);

  const cl::Runtime &rt_;
  DetectionConfig cfg_;
  cl::StreamSizes sizes_;
  Form form_ = Form::Emulated;
  cl::Queue read_queue_, write_queue_;  // one queue in the emulated form
  // The channel form's two ends, or the emulated form's five stages.
  cl::TypedKernel<cl::StreamReadChannelsArg> channel_read_;
  cl::TypedKernel<cl::StreamWriteChannelsArg> channel_write_;
  cl::TypedKernel<cl::StreamReadEmulatedArg> emulated_read_;
  cl::TypedKernel<cl::StreamSegmentArg> segment_;
  cl::TypedKernel<cl::StreamSobelArg> sobel_;
  cl::TypedKernel<cl::StreamCswArg> csw_;
  cl::TypedKernel<cl::StreamWriteEmulatedArg> emulated_write_;
  cl::Buffer mosaic_, raw_, mask_, edges_, scores_, counter_, list_;
  cl::Event upload_ev_[4];
  int upload_events_ = 0;
  std::vector<uint32_t> found_;
  std::vector<cl_uint2> staging_;
};

}  // namespace mrt::detect
