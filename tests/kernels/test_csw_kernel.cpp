// csw_votes against the host reference, for the circle tables the tracker
// uses (16 and 32 points, several radii).
#include <catch2/catch.hpp>

#include "detect/circle_offsets.hpp"
#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

// With skip = true the kernel gets the edges' block map (as sobel_edges
// makes it) and must give the same scores, skipping blocks with no edge in
// reach.
std::vector<uint8_t> run_csw(const Build &b, const std::vector<uint8_t> &edges, int w, int h,
                             const std::vector<cl_short2> &offsets, int num_colors, bool skip = true) {
  size_t n = static_cast<size_t>(w) * h * num_colors;
  cl::Kernel k = cl::make_kernel(b.program, "csw_votes");
  cl::Buffer in = upload(edges);
  cl::Buffer table = upload(offsets);
  cl::Buffer out = filled_buffer<cl_uchar>(n);
  cl::Buffer blocks = upload(reference::block_map(edges, w, h, int(b.tuning.pixel_vec), int(b.tuning.pixel_rows)));
  cl::set_args(k.get(), in, cl_int(w), cl_int(h), table, cl_int(offsets.size()), cl_int(num_colors),
               out, skip ? blocks.get() : cl_mem(nullptr), cl_int(detect::max_offset(offsets)));
  launch_pixels(b.tuning, k.get(), w, h);
  return download<uint8_t>(out, n);
}

}  // namespace

TEST_CASE("csw_votes equals the reference", "[kernels][csw]") {
  struct Size {
    int w, h;
  };
  for (Size sz : {Size{130, 66}, Size{20, 17}})
    for (int points : {16, 32})
      for (float radius : {3.0f, 6.0f, 6.5f, 13.0f})
        for (int num_colors : {1, 2}) {
          INFO(sz.w << "x" << sz.h << " points " << points << " radius " << radius << " colours "
                    << num_colors);
          auto offsets = detect::circle_offsets(radius, points);
          auto ref_offsets = to_reference(offsets);
          auto rings = ring_edges(sz.w, sz.h, radius, num_colors, 3);
          auto want = reference::csw(rings, sz.w, sz.h, ref_offsets, num_colors);
          for (const Build &b : builds()) {
            INFO(b.name);
            CHECK(run_csw(b, rings, sz.w, sz.h, offsets, num_colors) == want);
            CHECK(run_csw(b, rings, sz.w, sz.h, offsets, num_colors, false) == want);
          }
          auto noise = random_edges(sz.w, sz.h, 30, num_colors, 4);
          CHECK(run_csw(builds()[0], noise, sz.w, sz.h, offsets, num_colors) ==
                reference::csw(noise, sz.w, sz.h, ref_offsets, num_colors));
        }
}

TEST_CASE("csw_votes peaks at ring centres", "[kernels][csw]") {
  // One ring of radius 6 (the downscaled marker): its centre must reach the
  // 62.5 % threshold the tracker uses.
  const int w = 64, h = 48;
  const reference::Rgb red{220, 40, 40};
  auto img = ring_image(w, h, {{30, 20, 6.5, red}}, 8);
  const mrt_hsv_range ranges[2] = {kRed, kBlue};
  auto m = mosaic(img, w, h, w, MRT_BAYER_GRBG, 9);
  auto edges = reference::sobel(reference::segment(m, w, w, h, MRT_BAYER_GRBG, 1, ranges, 1), w, h,
                                32, false);
  auto scores = run_csw(builds()[0], edges, w, h, detect::circle_offsets(6.0f, 16), 1);
  int best = 0;
  for (int y = 18; y <= 22; ++y)
    for (int x = 28; x <= 32; ++x)
      best = std::max<int>(best, scores[static_cast<size_t>(y) * w + x]);
  CHECK(best >= 10);
}

TEST_CASE("csw_votes saturates long offset tables at 255", "[kernels][csw]") {
  // More points than one uchar count holds: the kernel counts in chunks and
  // saturates, like the reference's min(count, 255). Dense edges of both
  // colours make counts pass 255 inside the frame, and frame edges keep
  // some below it.
  const int w = 45, h = 21;
  auto offsets = detect::circle_offsets(5.0f, 300);
  auto ref_offsets = to_reference(offsets);
  for (int num_colors : {1, 2}) {
    INFO("colours " << num_colors);
    auto dense = random_edges(w, h, 95, num_colors, 8);
    auto want = reference::csw(dense, w, h, ref_offsets, num_colors);
    int saturated = 0, below = 0;
    for (uint8_t s : want) saturated += s == 255, below += s > 0 && s < 255;
    CHECK(saturated > 0);
    CHECK(below > 0);
    for (const Build &b : builds()) {
      INFO(b.name);
      CHECK(run_csw(b, dense, w, h, offsets, num_colors) == want);
    }
  }
}
