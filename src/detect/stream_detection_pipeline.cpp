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
  read_ = cl::make_kernel(prog, "stream_read");
  write_ = cl::make_kernel(prog, "stream_write");
  // The two forms' stream_read differ in their arguments: the emulated one
  // takes (mosaic, height, stream buffer), the channel one the frame's
  // parameters that it sends down the bands.
  const cl_uint read_args = kernel_args(read_.get());
  if (read_args == 3) form_ = Form::Emulated;
  else if (read_args == 10) form_ = Form::Channels;
  else
    throw refused(rt, "its stream_read takes " + std::to_string(read_args) +
                          " arguments, neither the emulated form's 3 nor the channel form's 10");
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

  const cl_int height = cl_int(H), nc = cfg.num_colors;
  const cl_uint lo0 = pack_hsv_low(cfg.colors[0]), hi0 = pack_hsv_high(cfg.colors[0]);
  const mrt_hsv_range &c1 = cfg.num_colors > 1 ? cfg.colors[1] : cfg.colors[0];
  const cl_uint lo1 = pack_hsv_low(c1), hi1 = pack_hsv_high(c1);
  if (form_ == Form::Channels) {
    // stream_write drains the pipeline while stream_read feeds it: two
    // queues, so that neither waits for the other to end.
    write_queue_ = rt.make_queue();
    cl::set_args(read_.get(), mosaic_, height, cl_int(cfg.bayer), lo0, hi0, lo1, hi1, nc,
                 cl_int(cfg.sobel_threshold), cl_int(cfg.sobel_exact ? 1 : 0));
    cl::set_args(write_.get(), height, nc, cl_int(cfg.vote_threshold), cl_uint(cfg.max_candidates), counter_, list_);
    return;
  }
  segment_ = cl::make_kernel(prog, "stream_segment");
  sobel_ = cl::make_kernel(prog, "stream_sobel");
  csw_ = cl::make_kernel(prog, "stream_csw");
  raw_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, W * H * bands);
  mask_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * bands);
  edges_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * bands);
  scores_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * bands * 2);
  cl::set_args(read_.get(), mosaic_, height, raw_);
  // Band (argument 0) is set per launch.
  cl::set_args(segment_.get(), cl_int(0), height, cl_int(cfg.bayer), lo0, hi0, lo1, hi1, nc, raw_, mask_);
  cl::set_args(sobel_.get(), cl_int(0), height, cl_int(cfg.sobel_threshold), cl_int(cfg.sobel_exact ? 1 : 0), mask_,
               edges_);
  cl::set_args(csw_.get(), cl_int(0), height, edges_, scores_);
  cl::set_args(write_.get(), height, nc, cl_int(cfg.vote_threshold), cl_uint(cfg.max_candidates), scores_, counter_,
               list_);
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
  task(q, read_.get(), read_ev, "enqueue stream_read");
  for (cl_int b = 0; b < bands; ++b) {
    cl::set_args(segment_.get(), b);
    task(q, segment_.get(), seg_ev[size_t(b)], "enqueue stream_segment");
    cl::set_args(sobel_.get(), b);
    task(q, sobel_.get(), sob_ev[size_t(b)], "enqueue stream_sobel");
    cl::set_args(csw_.get(), b);
    task(q, csw_.get(), csw_ev[size_t(b)], "enqueue stream_csw");
  }
  task(q, write_.get(), write_ev, "enqueue stream_write");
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
  task(write_queue_.get(), write_.get(), write_ev, "enqueue stream_write");
  cl::cl_check(clFlush(write_queue_.get()), "clFlush(stream_write)");
  task(read_queue_.get(), read_.get(), read_ev, "enqueue stream_read");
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
