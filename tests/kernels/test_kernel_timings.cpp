// Hidden (run with "[.perf]"): device times of each kernel on a 2048 x 2048
// arena frame with 64 markers, full resolution and downscaled, as PoCL
// profiling reports them. Also checks on this large frame that CHT == CSW and
// that every marker yields candidates.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>

#include "detect/circle_offsets.hpp"
#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

// Best of a few runs: the first one also pays for PoCL's per-size compile.
template <typename F>
double best_ms(F &&run) {
  double best = 1e30;
  for (int i = 0; i < 10; ++i) best = std::min(best, run());
  return best;
}

}  // namespace

TEST_CASE("kernel times on a 2048 x 2048 frame", "[.perf]") {
  const int w = 2048, h = 2048;
  const reference::Rgb red{220, 40, 40};
  std::vector<Ring> rings;
  for (int i = 0; i < 64; ++i)
    rings.push_back({128.0 + 256 * (i % 8), 128.0 + 256 * (i / 8), 13, red});
  auto frame = mosaic(ring_image(w, h, rings, 1), w, h, w, MRT_BAYER_GRBG, 2);
  const cl::DeviceTuning &t = runtime().tuning();
  cl_program prog = runtime().program();
  cl::Buffer mosaic_buf = upload(frame);
  std::printf("device: %s\n", runtime().device_name().c_str());

  for (int step : {2, 1}) {
    const int ow = w / step, oh = h / step;
    const size_t plane = static_cast<size_t>(ow) * oh;
    auto offsets = detect::circle_offsets(13.0f / step, 16);
    cl::Buffer mask = filled_buffer<cl_uchar>(plane), edges = filled_buffer<cl_uchar>(plane);
    cl::Buffer csw = filled_buffer<cl_uchar>(plane), cht = filled_buffer<cl_uchar>(plane);
    cl::Buffer table = upload(offsets), counter = upload(std::vector<cl_uint>{0});
    const cl_uint capacity = 262144;
    cl::Buffer list = filled_buffer<cl_uint2>(capacity);
    const size_t blocks = cl::pixel_items_x(t, size_t(ow)) * cl::pixel_items_y(t, size_t(oh));
    cl::Buffer mask_blocks = filled_buffer<cl_uchar>(blocks), edge_blocks = filled_buffer<cl_uchar>(blocks);

    cl::Kernel seg = cl::make_kernel(prog, "segment_colors");
    cl::set_args(seg.get(), mosaic_buf, cl_int(w), cl_int(w), cl_int(h), cl_int(MRT_BAYER_GRBG),
                 cl_int(step), cl_int(ow), cl_int(oh), pack_lo(kRed), pack_hi(kRed), pack_lo(kBlue),
                 pack_hi(kBlue), cl_int(1), mask, mask_blocks);
    cl::Kernel sob = cl::make_kernel(prog, "sobel_edges");
    cl::set_args(sob.get(), mask, cl_int(ow), cl_int(oh), cl_int(32), cl_int(0), edges, mask_blocks,
                 edge_blocks);
    cl::Kernel kcsw = cl::make_kernel(prog, "csw_votes");
    cl::set_args(kcsw.get(), edges, cl_int(ow), cl_int(oh), table, cl_int(16), cl_int(1), csw, edge_blocks, cl_mem(nullptr),
                 cl_int(detect::max_offset(offsets)), cl_int(10), cl_uint(0), cl_mem(nullptr), cl_mem(nullptr));
    cl::Kernel kcht = cl::make_kernel(prog, "cht_votes");
    cl::set_args(kcht.get(), edges, cl_int(ow), cl_int(oh), table, cl_int(16),
                 cl_int(detect::max_offset(offsets)), cl_int(1), cht);
    cl::Kernel kcmp = cl::make_kernel(prog, "compact_candidates");
    cl::set_args(kcmp.get(), csw, cl_int(ow), cl_int(oh), cl_int(1), cl_int(10), capacity, counter,
                 list);

    double t_seg = best_ms([&] { return launch_pixels(t, seg.get(), ow, oh); });
    double t_sob = best_ms([&] { return launch_pixels(t, sob.get(), ow, oh); });
    double t_csw = best_ms([&] { return launch_pixels(t, kcsw.get(), ow, oh); });
    size_t tiles =
        ((ow + t.cht_tile_x - 1) / t.cht_tile_x) * ((oh + t.cht_tile_y - 1) / t.cht_tile_y);
    size_t cht_global = tiles * t.cht_local, cht_local = t.cht_local;
    double t_cht = best_ms([&] { return launch(kcht.get(), 1, &cht_global, &cht_local); });
    // The pipeline's launch (cl::compact_groups).
    size_t cmp_local = t.compact_local;
    size_t cmp_global = cl::compact_groups(t, plane) * cmp_local;
    cl_uint found = 0;
    double t_cmp = best_ms([&] {
      cl_uint zero = 0;
      clEnqueueWriteBuffer(runtime().queue(), counter.get(), CL_TRUE, 0, 4, &zero, 0, nullptr,
                           nullptr);
      double ms = launch(kcmp.get(), 1, &cmp_global, &cmp_local);
      found = download<cl_uint>(counter, 1)[0];
      return ms;
    });
    std::printf(
        "step %d (%dx%d): segment %.2f ms, sobel %.2f ms, csw %.2f ms, cht %.2f ms, "
        "compact %.2f ms (%u candidates)\n",
        step, ow, oh, t_seg, t_sob, t_csw, t_cht, t_cmp, found);
    CHECK(download<uint8_t>(cht, plane) == download<uint8_t>(csw, plane));
    CHECK(found >= 64);
  }
}
