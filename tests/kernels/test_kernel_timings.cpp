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
  std::vector<reference::Rgb> tinted_image = ring_image(w, h, rings, 1);
  for (reference::Rgb &c : tinted_image) {
    c.r = int(c.r / 1.3 + 0.5);
    c.b = std::min(255, int(c.b / 0.7 + 0.5));
  }
  cl::Buffer tinted_buf = upload(mosaic(tinted_image, w, h, w, MRT_BAYER_GRBG, 2));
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

    cl::TypedKernel<cl::SegmentColorsArg> seg(prog);
    {
      using A = cl::SegmentColorsArg;
      seg.set(A::mosaic, mosaic_buf);
      seg.set(A::stride, cl_int(w));
      seg.set(A::width, cl_int(w));
      seg.set(A::height, cl_int(h));
      seg.set(A::bayer, cl_int(MRT_BAYER_GRBG));
      seg.set(A::step, cl_int(step));
      seg.set(A::out_width, cl_int(ow));
      seg.set(A::out_height, cl_int(oh));
      seg.set(A::range0_lo, pack_lo(kRed));
      seg.set(A::range0_hi, pack_hi(kRed));
      seg.set(A::range1_lo, pack_lo(kBlue));
      seg.set(A::range1_hi, pack_hi(kBlue));
      seg.set(A::num_colors, cl_int(1));
      seg.set(A::mask, mask);
      seg.set(A::flags, mask_blocks);
    }
    cl::Buffer gains = bind_white_balance(seg, no_white_balance(w, h));
    cl::TypedKernel<cl::SobelEdgesArg> sob(prog);
    {
      using A = cl::SobelEdgesArg;
      sob.set(A::mask, mask);
      sob.set(A::width, cl_int(ow));
      sob.set(A::height, cl_int(oh));
      sob.set(A::threshold, cl_int(32));
      sob.set(A::exact, cl_int(0));
      sob.set(A::edges, edges);
      sob.set(A::mask_flags, mask_blocks);
      sob.set(A::edge_flags, edge_blocks);
    }
    cl::TypedKernel<cl::CswVotesArg> kcsw(prog);
    {
      using A = cl::CswVotesArg;
      kcsw.set(A::edges, edges);
      kcsw.set(A::width, cl_int(ow));
      kcsw.set(A::height, cl_int(oh));
      kcsw.set(A::offsets, table);
      kcsw.set(A::n_points, cl_int(16));
      kcsw.set(A::num_colors, cl_int(1));
      kcsw.set(A::scores, csw);
      kcsw.set(A::edge_flags, edge_blocks);
      kcsw.set(A::score_flags, nullptr);
      kcsw.set(A::reach, cl_int(detect::max_offset(offsets)));
      // No list: compact_candidates below compacts the scores.
      kcsw.set(A::threshold, cl_int(10));
      kcsw.set(A::capacity, cl_uint(0));
      kcsw.set(A::counter, nullptr);
      kcsw.set(A::list, nullptr);
    }
    cl::TypedKernel<cl::ChtVotesArg> kcht(prog);
    {
      using A = cl::ChtVotesArg;
      kcht.set(A::edges, edges);
      kcht.set(A::width, cl_int(ow));
      kcht.set(A::height, cl_int(oh));
      kcht.set(A::offsets, table);
      kcht.set(A::n_points, cl_int(16));
      kcht.set(A::max_offset, cl_int(detect::max_offset(offsets)));
      kcht.set(A::num_colors, cl_int(1));
      kcht.set(A::scores, cht);
    }
    cl::TypedKernel<cl::CompactCandidatesArg> kcmp(prog);
    {
      using A = cl::CompactCandidatesArg;
      kcmp.set(A::scores, csw);
      kcmp.set(A::width, cl_int(ow));
      kcmp.set(A::height, cl_int(oh));
      kcmp.set(A::num_colors, cl_int(1));
      kcmp.set(A::threshold, cl_int(10));
      kcmp.set(A::capacity, capacity);
      kcmp.set(A::counter, counter);
      kcmp.set(A::list, list);
    }

    // The frame through cameras 30 % off (R / 1.3, B / 0.7 in every
    // region) balanced back by gains 1.3 / 1 / 0.7, as the tracker would:
    // the cost of balancing, with the floor grey again.
    decode::WhiteBalance balance;
    balance.grid = decode::make_region_grid(w, h, 2, 2);
    for (int i = 0; i < balance.grid.count(); ++i)
      balance.gains.push_back({decode::kGainOne * 13 / 10, decode::kGainOne, decode::kGainOne * 7 / 10});
    gains = bind_white_balance(seg, balance);
    seg.set(cl::SegmentColorsArg::mosaic, tinted_buf);
    const double t_seg_balanced = best_ms([&] { return launch_pixels(t, seg.get(), ow, oh); });
    seg.set(cl::SegmentColorsArg::mosaic, mosaic_buf);
    gains = bind_white_balance(seg, no_white_balance(w, h));
    double t_seg = best_ms([&] { return launch_pixels(t, seg.get(), ow, oh); });
    std::printf("step %d: segment %.2f ms with gains 1, %.2f ms on 30 %% off cameras balanced by 2 x 2 gains\n", step,
                t_seg, t_seg_balanced);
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
