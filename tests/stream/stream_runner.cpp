#include "stream_runner.hpp"

#include "cl/cl_handles.hpp"
#include "detect/circle_offsets.hpp"

namespace mrt::test {

namespace {

void run_task(cl_command_queue q, cl_kernel k) {
  const size_t one = 1;
  cl::cl_check(clEnqueueNDRangeKernel(q, k, 1, nullptr, &one, &one, 0, nullptr, nullptr), "enqueue stream stage");
}

template <typename T>
std::vector<T> read_back(cl_command_queue q, const cl::Buffer &b, size_t offset_elems, size_t n) {
  std::vector<T> out(n);
  if (n)
    cl::cl_check(clEnqueueReadBuffer(q, b.get(), CL_TRUE, offset_elems * sizeof(T), n * sizeof(T), out.data(), 0,
                                     nullptr, nullptr),
                 "read stream");
  return out;
}

}  // namespace

std::string emulated_stream_options(const detect::DetectionConfig &cfg, int streams) {
  return "-DMRT_STREAM_EMULATE=1 " + cl::stream_defines(cfg, streams);
}

std::vector<StreamBandOutput> run_stream(const cl::Runtime &rt, const detect::DetectionConfig &cfg, int streams,
                                         const std::vector<uint8_t> &mosaic) {
  const cl_context ctx = rt.context();
  const cl_command_queue q = rt.queue();
  const size_t W = size_t(cfg.width), H = size_t(cfg.height);
  const size_t grid = size_t(cfg.grid_width()) * cfg.grid_height();
  const int radius = detect::max_offset(detect::circle_offsets(cfg.circle_radius, cfg.votes));
  const cl_uint capacity = cfg.max_candidates;

  cl::Buffer frame = cl::make_buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, W * H,
                                     const_cast<uint8_t *>(mosaic.data()));
  cl::Buffer raw = cl::make_buffer(ctx, CL_MEM_READ_WRITE, W * H * streams);
  cl::Buffer mask = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * streams);
  cl::Buffer edges = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * streams);
  cl::Buffer scores = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * streams * 2);
  cl::Buffer counter = cl::make_buffer(ctx, CL_MEM_READ_WRITE, sizeof(cl_uint) * streams);
  cl::Buffer list = cl::make_buffer(ctx, CL_MEM_READ_WRITE, sizeof(cl_uint2) * capacity * streams);

  const cl_program prog = rt.program();
  cl::Kernel read = cl::make_kernel(prog, "stream_read"), segment = cl::make_kernel(prog, "stream_segment");
  cl::Kernel sobel = cl::make_kernel(prog, "stream_sobel"), csw = cl::make_kernel(prog, "stream_csw");
  cl::Kernel write = cl::make_kernel(prog, "stream_write");

  const cl_int height = cl_int(H), nc = cfg.num_colors;
  const mrt_hsv_range &c0 = cfg.colors[0];
  const mrt_hsv_range &c1 = cfg.num_colors > 1 ? cfg.colors[1] : cfg.colors[0];
  cl::set_args(read.get(), frame, height, raw);
  run_task(q, read.get());
  for (cl_int b = 0; b < streams; ++b) {
    cl::set_args(segment.get(), b, height, cl_int(cfg.bayer), cl_uint(detect::pack_hsv_low(c0)),
                 cl_uint(detect::pack_hsv_high(c0)), cl_uint(detect::pack_hsv_low(c1)),
                 cl_uint(detect::pack_hsv_high(c1)), nc, raw, mask);
    run_task(q, segment.get());
    cl::set_args(sobel.get(), b, height, cl_int(cfg.sobel_threshold), cl_int(cfg.sobel_exact ? 1 : 0), mask, edges);
    run_task(q, sobel.get());
    cl::set_args(csw.get(), b, height, edges, scores);
    run_task(q, csw.get());
  }
  cl::set_args(write.get(), height, nc, cl_int(cfg.vote_threshold), capacity, scores, counter, list);
  run_task(q, write.get());

  const std::vector<cl_uint> found = read_back<cl_uint>(q, counter, 0, size_t(streams));
  const size_t gw = size_t(cfg.grid_width());
  std::vector<StreamBandOutput> out(static_cast<size_t>(streams));
  for (int b = 0; b < streams; ++b) {
    StreamBandOutput &o = out[size_t(b)];
    o.rows = cl::stream_band(cfg, radius, streams, b);
    o.mask = read_back<uint8_t>(q, mask, b * grid, size_t(o.rows.m1 - o.rows.m0) * gw);
    o.edges = read_back<uint8_t>(q, edges, b * grid, size_t(o.rows.e1 - o.rows.e0) * gw);
    o.scores = read_back<uint8_t>(q, scores, 2 * b * grid, 2 * size_t(o.rows.g1 - o.rows.g0) * gw);
    o.found = found[size_t(b)];
    const auto entries = read_back<cl_uint2>(q, list, size_t(b) * capacity, std::min<size_t>(o.found, capacity));
    for (const cl_uint2 &e : entries)
      o.candidates.push_back({uint16_t(e.s[0] & 0xFFFF), uint16_t(e.s[0] >> 16), uint8_t(e.s[1] & 0xFF),
                              uint8_t((e.s[1] >> 8) & 0xFF)});
  }
  return out;
}

}  // namespace mrt::test
