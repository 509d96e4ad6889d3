#include "detect/stream_detection_pipeline.hpp"

#include <algorithm>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mrt::detect {

namespace {

// From the earliest start to the latest end of a set of concurrent commands.
double span_ms(const cl::Event &a, const cl::Event &b) {
  cl_ulong s[2] = {0, 0}, e[2] = {0, 0};
  const cl::Event *ev[2] = {&a, &b};
  for (int i = 0; i < 2; ++i)
    if (!*ev[i] ||
        clGetEventProfilingInfo(ev[i]->get(), CL_PROFILING_COMMAND_START, sizeof(s[i]), &s[i], nullptr) != CL_SUCCESS ||
        clGetEventProfilingInfo(ev[i]->get(), CL_PROFILING_COMMAND_END, sizeof(e[i]), &e[i], nullptr) != CL_SUCCESS)
      return 0.0;
  const cl_ulong t0 = std::min(s[0], s[1]), t1 = std::max(e[0], e[1]);
  return t1 > t0 ? (t1 - t0) * 1e-6 : 0.0;
}

cl_uint kernel_args(cl_kernel k) {
  cl_uint n = 0;
  cl::cl_check(clGetKernelInfo(k, CL_KERNEL_NUM_ARGS, sizeof(n), &n, nullptr), "clGetKernelInfo(CL_KERNEL_NUM_ARGS)");
  return n;
}

cl::ClError refused(const cl::Runtime &rt, const std::string &why) {
  const std::string what = rt.binary_path().empty() ? "the streaming program for " + rt.device_name()
                                                    : "streaming program binary '" + rt.binary_path() + "'";
  return cl::ClError(CL_INVALID_BINARY, what + " does not fit the tracker: " + why);
}

// The run-time arguments that the stages share, as the kernels take them.
struct StageParams {
  cl_int height, bayer, num_colors, sobel_threshold, sobel_exact, vote_threshold;
  cl_uint r0lo, r0hi, r1lo, r1hi;  // packed HSV ranges (kernels/prelude.cl)
  cl_uint capacity;                // of each band's candidate list
};

StageParams stage_params(const DetectionConfig &cfg) {
  const mrt_hsv_range &c1 = cfg.num_colors > 1 ? cfg.colors[1] : cfg.colors[0];
  StageParams p;
  p.height = cl_int(cfg.height);
  p.bayer = cl_int(cfg.bayer);
  p.num_colors = cl_int(cfg.num_colors);
  p.sobel_threshold = cl_int(cfg.sobel_threshold);
  p.sobel_exact = cl_int(cfg.sobel_exact ? 1 : 0);
  p.vote_threshold = cl_int(cfg.vote_threshold);
  p.r0lo = pack_hsv_low(cfg.colors[0]);
  p.r0hi = pack_hsv_high(cfg.colors[0]);
  p.r1lo = pack_hsv_low(c1);
  p.r1hi = pack_hsv_high(c1);
  p.capacity = cl_uint(cfg.max_candidates);
  return p;
}

RawCandidate unpack(const cl_uint2 &e) {
  return RawCandidate{uint16_t(e.s[0] & 0xFFFF), uint16_t(e.s[0] >> 16), uint8_t(e.s[1] & 0xFF),
                      uint8_t((e.s[1] >> 8) & 0xFF)};
}

}  // namespace

bool StreamDetectionPipeline::holds_stream_kernels(cl_program program) {
  size_t len = 0;
  if (clGetProgramInfo(program, CL_PROGRAM_KERNEL_NAMES, 0, nullptr, &len) != CL_SUCCESS || len == 0) return false;
  std::string names(len, '\0');
  if (clGetProgramInfo(program, CL_PROGRAM_KERNEL_NAMES, len, names.data(), nullptr) != CL_SUCCESS) return false;
  names.resize(names.find('\0') == std::string::npos ? names.size() : names.find('\0'));
  bool read = false, write = false;
  std::istringstream in(names);
  for (std::string name; std::getline(in, name, ';');) {
    read |= name == "stream_read";
    write |= name == "stream_write";
  }
  return read && write;
}

StreamDetectionPipeline::StreamDetectionPipeline(const cl::Runtime &rt, const DetectionConfig &cfg)
    : rt_(rt), cfg_(cfg) {
  try {
    sizes_ = cl::parse_stream_sizes(rt.build_options());
  } catch (const std::invalid_argument &e) {
    throw refused(rt, e.what());
  }
  const std::string why = cl::stream_mismatch(sizes_, cfg);
  if (!why.empty()) throw refused(rt, why);

  const cl_program prog = rt.program();
  // The two forms' stream_read differ in their arguments: the emulated one
  // takes (mosaic, height, stream buffer), the channel one the frame's
  // parameters that it sends down the bands.
  const cl_uint read_args = kernel_args(cl::make_kernel(prog, "stream_read").get());
  const cl_uint emulated_args = cl::arg_count<cl::StreamReadEmulatedArg>();
  const cl_uint channel_args = cl::arg_count<cl::StreamReadChannelsArg>();
  if (read_args == emulated_args) form_ = Form::Emulated;
  else if (read_args == channel_args) form_ = Form::Channels;
  else
    throw refused(rt, "its stream_read takes " + std::to_string(read_args) + " arguments, neither the emulated form's " +
                          std::to_string(emulated_args) + " nor the channel form's " + std::to_string(channel_args));
  if ((form_ == Form::Emulated) != sizes_.emulated)
    throw refused(rt, std::string("its kernels are the ") + (form_ == Form::Emulated ? "emulated" : "channel") +
                          " form but its build options say " +
                          (sizes_.emulated ? "-DMRT_STREAM_EMULATE=1" : "no -DMRT_STREAM_EMULATE"));

  const cl_context ctx = rt.context();
  const size_t W = size_t(cfg.width), H = size_t(cfg.height);
  const size_t grid = size_t(cfg.grid_width()) * size_t(cfg.grid_height());
  const size_t bands = size_t(sizes_.bands);
  read_queue_ = rt.make_queue();
  mosaic_ = cl::make_buffer(ctx, CL_MEM_READ_ONLY, W * H);
  counter_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, sizeof(cl_uint) * bands);
  list_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, sizeof(cl_uint2) * size_t(cfg.max_candidates) * bands);
  found_.assign(bands, 0);

  if (form_ == Form::Channels) {
    // stream_write drains the pipeline while stream_read feeds it: two
    // queues, so that neither waits for the other to end.
    write_queue_ = rt.make_queue();
    channel_read_ = cl::TypedKernel<cl::StreamReadChannelsArg>(prog);
    channel_write_ = cl::TypedKernel<cl::StreamWriteChannelsArg>(prog);
    bind_channel_ends();
    return;
  }
  emulated_read_ = cl::TypedKernel<cl::StreamReadEmulatedArg>(prog);
  segment_ = cl::TypedKernel<cl::StreamSegmentArg>(prog);
  sobel_ = cl::TypedKernel<cl::StreamSobelArg>(prog);
  csw_ = cl::TypedKernel<cl::StreamCswArg>(prog);
  emulated_write_ = cl::TypedKernel<cl::StreamWriteEmulatedArg>(prog);
  raw_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, W * H * bands);
  mask_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * bands);
  edges_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * bands);
  scores_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * bands * 2);
  bind_emulated_stages();
}

void StreamDetectionPipeline::bind_channel_ends() {
  using Read = cl::StreamReadChannelsArg;
  const StageParams p = stage_params(cfg_);
  channel_read_.set(Read::mosaic, mosaic_);
  channel_read_.set(Read::height, p.height);
  channel_read_.set(Read::bayer, p.bayer);
  channel_read_.set(Read::r0lo, p.r0lo);
  channel_read_.set(Read::r0hi, p.r0hi);
  channel_read_.set(Read::r1lo, p.r1lo);
  channel_read_.set(Read::r1hi, p.r1hi);
  channel_read_.set(Read::num_colors, p.num_colors);
  channel_read_.set(Read::sobel_threshold, p.sobel_threshold);
  channel_read_.set(Read::sobel_exact, p.sobel_exact);
  using Write = cl::StreamWriteChannelsArg;
  channel_write_.set(Write::height, p.height);
  channel_write_.set(Write::num_colors, p.num_colors);
  channel_write_.set(Write::threshold, p.vote_threshold);
  channel_write_.set(Write::capacity, p.capacity);
  channel_write_.set(Write::counter, counter_);
  channel_write_.set(Write::list, list_);
}

void StreamDetectionPipeline::bind_emulated_stages() {
  // Each stage's band is set per launch (run_emulated), the rest here.
  const StageParams p = stage_params(cfg_);
  using Read = cl::StreamReadEmulatedArg;
  emulated_read_.set(Read::mosaic, mosaic_);
  emulated_read_.set(Read::height, p.height);
  emulated_read_.set(Read::out, raw_);
  using Seg = cl::StreamSegmentArg;
  segment_.set(Seg::height, p.height);
  segment_.set(Seg::bayer, p.bayer);
  segment_.set(Seg::r0lo, p.r0lo);
  segment_.set(Seg::r0hi, p.r0hi);
  segment_.set(Seg::r1lo, p.r1lo);
  segment_.set(Seg::r1hi, p.r1hi);
  segment_.set(Seg::num_colors, p.num_colors);
  segment_.set(Seg::in, raw_);
  segment_.set(Seg::out, mask_);
  using Sob = cl::StreamSobelArg;
  sobel_.set(Sob::height, p.height);
  sobel_.set(Sob::threshold, p.sobel_threshold);
  sobel_.set(Sob::exact, p.sobel_exact);
  sobel_.set(Sob::in, mask_);
  sobel_.set(Sob::out, edges_);
  using Csw = cl::StreamCswArg;
  csw_.set(Csw::height, p.height);
  csw_.set(Csw::in, edges_);
  csw_.set(Csw::out, scores_);
  using Write = cl::StreamWriteEmulatedArg;
  emulated_write_.set(Write::height, p.height);
  emulated_write_.set(Write::num_colors, p.num_colors);
  emulated_write_.set(Write::threshold, p.vote_threshold);
  emulated_write_.set(Write::capacity, p.capacity);
  emulated_write_.set(Write::in, scores_);
  emulated_write_.set(Write::counter, counter_);
  emulated_write_.set(Write::list, list_);
}

cl::StreamBand StreamDetectionPipeline::band(int b) const { return cl::stream_band(cfg_, sizes_.radius, sizes_.bands, b); }

void StreamDetectionPipeline::upload_frame(const uint8_t *frame, size_t stride, size_t) {
  upload_events_ = 1;
  const size_t origin[3] = {0, 0, 0};
  const size_t region[3] = {size_t(cfg_.width), size_t(cfg_.height), 1};
  cl::cl_check(clEnqueueWriteBufferRect(read_queue_.get(), mosaic_.get(), CL_FALSE, origin, origin, region,
                                        size_t(cfg_.width), 0, stride, 0, frame, 0, nullptr, upload_ev_[0].out()),
               "upload frame");
}

void StreamDetectionPipeline::upload_tiles(const uint8_t *const tiles[4], size_t tile_stride) {
  upload_events_ = 4;
  enqueue_tile_upload(read_queue_.get(), mosaic_.get(), cfg_.width, cfg_.height, tiles, tile_stride, upload_ev_);
}

void StreamDetectionPipeline::task(cl_command_queue q, cl_kernel k, cl::Event &ev, const char *what) {
  const size_t one = 1;
  cl::cl_check(clEnqueueNDRangeKernel(q, k, 1, nullptr, &one, &one, 0, nullptr, ev.out()), what);
}

void StreamDetectionPipeline::run_emulated(DeviceTimes &times) {
  const cl_command_queue q = read_queue_.get();
  const int bands = sizes_.bands;
  cl::Event read_ev, write_ev;
  const size_t nb = static_cast<size_t>(bands);
  std::vector<cl::Event> seg_ev(nb), sob_ev(nb), csw_ev(nb);
  task(q, emulated_read_.get(), read_ev, "enqueue stream_read");
  for (cl_int b = 0; b < bands; ++b) {
    segment_.set(cl::StreamSegmentArg::band, b);
    task(q, segment_.get(), seg_ev[size_t(b)], "enqueue stream_segment");
    sobel_.set(cl::StreamSobelArg::band, b);
    task(q, sobel_.get(), sob_ev[size_t(b)], "enqueue stream_sobel");
    csw_.set(cl::StreamCswArg::band, b);
    task(q, csw_.get(), csw_ev[size_t(b)], "enqueue stream_csw");
  }
  task(q, emulated_write_.get(), write_ev, "enqueue stream_write");
  cl::cl_check(clFinish(q), "clFinish(stream pipeline)");
  times.segment_ms = cl::event_ms(read_ev);
  for (int b = 0; b < bands; ++b) {
    times.segment_ms += cl::event_ms(seg_ev[size_t(b)]);
    times.sobel_ms += cl::event_ms(sob_ev[size_t(b)]);
    times.detect_ms += cl::event_ms(csw_ev[size_t(b)]);
  }
  times.compact_ms = cl::event_ms(write_ev);
}

void StreamDetectionPipeline::run_channels(DeviceTimes &times) {
  // The autorun stages and their channels are one pipeline per device,
  // shared by every tracker of the context: one frame at a time goes
  // through it, the reader's pixels followed by the writer's candidates.
  std::lock_guard<std::mutex> lock(rt_.stream_pipeline_mutex());
  cl::Event read_ev, write_ev;
  task(write_queue_.get(), channel_write_.get(), write_ev, "enqueue stream_write");
  cl::cl_check(clFlush(write_queue_.get()), "clFlush(stream_write)");
  task(read_queue_.get(), channel_read_.get(), read_ev, "enqueue stream_read");
  cl::cl_check(clFlush(read_queue_.get()), "clFlush(stream_read)");
  cl::cl_check(clFinish(read_queue_.get()), "clFinish(stream_read)");
  cl::cl_check(clFinish(write_queue_.get()), "clFinish(stream_write)");
  // The stages run at once: the frame's time through the pipeline.
  times.detect_ms = span_ms(read_ev, write_ev);
}

void StreamDetectionPipeline::run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) {
  times = DeviceTimes{};
  if (form_ == Form::Channels) run_channels(times);
  else run_emulated(times);

  const cl_command_queue q = form_ == Form::Channels ? write_queue_.get() : read_queue_.get();
  const size_t bands = size_t(sizes_.bands);
  cl::Event count_ev;
  cl::cl_check(clEnqueueReadBuffer(q, counter_.get(), CL_TRUE, 0, sizeof(cl_uint) * bands, found_.data(), 0, nullptr,
                                   count_ev.out()),
               "read stream candidate counts");
  times.readback_ms = cl::event_ms(count_ev);
  uint64_t sum = 0;
  for (uint32_t f : found_) sum += f;
  total = uint32_t(std::min<uint64_t>(sum, UINT32_MAX));
  const size_t cap = size_t(cfg_.max_candidates);
  const size_t keep = size_t(std::min<uint64_t>(sum, cap));
  staging_.resize(keep);
  size_t filled = 0;
  for (size_t b = 0; b < bands && filled < keep; ++b) {
    const size_t n = std::min({size_t(found_[b]), cap, keep - filled});
    if (!n) continue;
    cl::Event ev;
    cl::cl_check(clEnqueueReadBuffer(q, list_.get(), CL_TRUE, sizeof(cl_uint2) * b * cap, sizeof(cl_uint2) * n,
                                     staging_.data() + filled, 0, nullptr, ev.out()),
                 "read stream candidates");
    times.readback_ms += cl::event_ms(ev);
    filled += n;
  }
  out.resize(filled);
  for (size_t i = 0; i < filled; ++i) out[i] = unpack(staging_[i]);
  for (int i = 0; i < upload_events_; ++i) times.upload_ms += cl::event_ms(upload_ev_[i]);
}

}  // namespace mrt::detect
