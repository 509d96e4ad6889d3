// Device times of each kernel on a 2048 x 2048 arena frame with 64
// markers, full resolution and downscaled, as PoCL profiling reports them
// (hidden, run with "[.perf]"). The same pipeline on a frame CI can afford
// checks, untimed, that CHT == CSW on a segmented, edge-filtered frame and
// that every marker off the frame's red blob yields candidates at its
// centre.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "detect/circle_offsets.hpp"
#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

// Best of `runs` runs: the first one also pays for PoCL's per-size compile.
template <typename F>
double best_ms(int runs, F &&run) {
  double best = 1e30;
  for (int i = 0; i < runs; ++i) best = std::min(best, run());
  return best;
}

struct PipelineRun {
  double t_seg = 0, t_sob = 0, t_csw = 0, t_cht = 0, t_cmp = 0;
  std::vector<uint8_t> csw, cht;  // score planes
  std::vector<cl_uint2> candidates;
};

// segment -> sobel -> csw / cht -> compact on a w x h mosaic, at `step`,
// each kernel run `runs` times.
PipelineRun run_pipeline(const std::vector<uint8_t> &frame, int w, int h, int step, int runs) {
  const cl::DeviceTuning &t = runtime().tuning();
  cl_program prog = runtime().program();
  cl::Buffer mosaic_buf = upload(frame);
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

  PipelineRun r;
  r.t_seg = best_ms(runs, [&] { return launch_pixels(t, seg.get(), ow, oh); });
  r.t_sob = best_ms(runs, [&] { return launch_pixels(t, sob.get(), ow, oh); });
  r.t_csw = best_ms(runs, [&] { return launch_pixels(t, kcsw.get(), ow, oh); });
  size_t tiles =
      ((ow + t.cht_tile_x - 1) / t.cht_tile_x) * ((oh + t.cht_tile_y - 1) / t.cht_tile_y);
  size_t cht_global = tiles * t.cht_local, cht_local = t.cht_local;
  r.t_cht = best_ms(runs, [&] { return launch(kcht.get(), 1, &cht_global, &cht_local); });
  // The pipeline's launch (cl::compact_groups).
  size_t cmp_local = t.compact_local;
  size_t cmp_global = cl::compact_groups(t, plane) * cmp_local;
  cl_uint found = 0;
  r.t_cmp = best_ms(runs, [&] {
    cl_uint zero = 0;
    clEnqueueWriteBuffer(runtime().queue(), counter.get(), CL_TRUE, 0, 4, &zero, 0, nullptr,
                         nullptr);
    double ms = launch(kcmp.get(), 1, &cmp_global, &cmp_local);
    found = download<cl_uint>(counter, 1)[0];
    return ms;
  });
  r.csw = download<uint8_t>(csw, plane);
  r.cht = download<uint8_t>(cht, plane);
  r.candidates = download<cl_uint2>(list, std::min<cl_uint>(found, capacity));
  return r;
}

// A w x h GRBG frame of red rings of radius 13 on a grid of `pitch`.
std::vector<Ring> ring_grid(int w, int h, int pitch) {
  const reference::Rgb red{220, 40, 40};
  std::vector<Ring> rings;
  for (int y = pitch / 2; y < h; y += pitch)
    for (int x = pitch / 2; x < w; x += pitch) rings.push_back({double(x), double(y), 13, red});
  return rings;
}

// Every ring has a candidate within 1.5 px (output pixels) of its centre,
// except rings on ring_image's red blob (centre (0.8 w, 0.3 h), radius
// 0.12 min(w, h)): red on red leaves them no outer edge, and at full
// resolution the voting circle misses their inner one. Returns how many
// rings were checked.
int check_every_ring_has_candidates(const PipelineRun &r, const std::vector<Ring> &rings, int step, int w, int h) {
  int checked = 0;
  for (const Ring &g : rings) {
    if (std::hypot(g.x - 0.8 * w, g.y - 0.3 * h) < 0.12 * std::min(w, h) + g.radius) continue;
    ++checked;
    int near = 0;
    for (const cl_uint2 &c : r.candidates) {
      const double x = double(c.s[0] & 0xffff), y = double(c.s[0] >> 16);
      near += std::hypot(x - g.x / step, y - g.y / step) <= 1.5;
    }
    INFO("ring at (" << g.x << ", " << g.y << "), step " << step << ", " << r.candidates.size() << " candidates");
    CHECK(near > 0);
  }
  return checked;
}

}  // namespace

TEST_CASE("segmented frame: CHT scores equal CSW's, every marker gives candidates", "[kernels][cht]") {
  // Several CHT tiles and compaction groups, both scales, at a size CI can
  // afford.
  const int w = 512, h = 384;
  const auto rings = ring_grid(w, h, 128);
  REQUIRE(rings.size() == 12);
  auto frame = mosaic(ring_image(w, h, rings, 1), w, h, w, MRT_BAYER_GRBG, 2);
  for (int step : {2, 1}) {
    INFO("step " << step);
    const PipelineRun r = run_pipeline(frame, w, h, step, 1);
    REQUIRE(r.csw.size() == size_t(w / step) * (h / step));
    CHECK(r.cht == r.csw);
    CHECK(check_every_ring_has_candidates(r, rings, step, w, h) == 12);  // none on the blob here
  }
}

TEST_CASE("kernel times on a 2048 x 2048 frame", "[.perf]") {
  const int w = 2048, h = 2048;
  const auto rings = ring_grid(w, h, 256);
  auto frame = mosaic(ring_image(w, h, rings, 1), w, h, w, MRT_BAYER_GRBG, 2);
  std::printf("device: %s\n", runtime().device_name().c_str());
  for (int step : {2, 1}) {
    const PipelineRun r = run_pipeline(frame, w, h, step, 10);
    std::printf(
        "step %d (%dx%d): segment %.2f ms, sobel %.2f ms, csw %.2f ms, cht %.2f ms, "
        "compact %.2f ms (%zu candidates)\n",
        step, w / step, h / step, r.t_seg, r.t_sob, r.t_csw, r.t_cht, r.t_cmp, r.candidates.size());
    CHECK(r.cht == r.csw);
    CHECK(check_every_ring_has_candidates(r, rings, step, w, h) == 61);  // 3 of the 64 touch the blob
  }
}
