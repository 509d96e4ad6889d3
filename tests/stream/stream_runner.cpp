#include "stream_runner.hpp"

#include <algorithm>

#include "cl/cl_handles.hpp"

namespace mrt::test {

namespace {

template <typename T>
std::vector<T> read_back(cl_command_queue q, cl_mem b, size_t offset_elems, size_t n) {
  std::vector<T> out(n);
  if (n)
    cl::cl_check(clEnqueueReadBuffer(q, b, CL_TRUE, offset_elems * sizeof(T), n * sizeof(T), out.data(), 0, nullptr,
                                     nullptr),
                 "read stream");
  return out;
}

}  // namespace

StreamRun run_stream(const cl::Runtime &rt, const detect::DetectionConfig &cfg, const std::vector<uint8_t> &mosaic) {
  detect::StreamDetectionPipeline st(rt, cfg);
  if (st.form() != detect::StreamDetectionPipeline::Form::Emulated)
    throw std::runtime_error("run_stream needs the emulated streaming form");
  st.upload_frame(mosaic.data(), size_t(cfg.width), mosaic.size());
  StreamRun run;
  detect::DeviceTimes times;
  st.run(run.merged, run.total, times);

  const cl_command_queue q = st.queue();
  const size_t gw = size_t(cfg.grid_width()), grid = gw * size_t(cfg.grid_height());
  const size_t capacity = st.band_capacity();
  run.bands.resize(size_t(st.streams()));
  for (int b = 0; b < st.streams(); ++b) {
    StreamBandOutput &o = run.bands[size_t(b)];
    o.rows = st.band(b);
    o.mask = read_back<uint8_t>(q, st.mask_buffer(), b * grid, size_t(o.rows.m1 - o.rows.m0) * gw);
    o.edges = read_back<uint8_t>(q, st.edge_buffer(), b * grid, size_t(o.rows.e1 - o.rows.e0) * gw);
    o.scores = read_back<uint8_t>(q, st.score_buffer(), 2 * b * grid, 2 * size_t(o.rows.g1 - o.rows.g0) * gw);
    o.found = st.band_found()[size_t(b)];
    const auto entries =
        read_back<cl_uint2>(q, st.list_buffer(), size_t(b) * capacity, std::min<size_t>(o.found, capacity));
    for (const cl_uint2 &e : entries)
      o.candidates.push_back({uint16_t(e.s[0] & 0xFFFF), uint16_t(e.s[0] >> 16), uint8_t(e.s[1] & 0xFF),
                              uint8_t((e.s[1] >> 8) & 0xFF)});
  }
  return run;
}

}  // namespace mrt::test
