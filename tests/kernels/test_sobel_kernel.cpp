// sobel_edges against the host reference, bit for bit.
#include <catch2/catch.hpp>

#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

// With skip = true the kernel gets the mask's block map (as segment_colors
// makes it) and must give the same edges, skipping empty blocks, and the
// block map of its own edges.
std::vector<uint8_t> run_sobel(const Build &b, const std::vector<uint8_t> &mask, int w, int h,
                               int threshold, bool exact, bool skip = true) {
  cl::Kernel k = cl::make_kernel(b.program, "sobel_edges");
  cl::Buffer in = upload(mask);
  cl::Buffer out = filled_buffer<cl_uchar>(mask.size());
  const int bw = int(b.tuning.pixel_vec), bh = int(b.tuning.pixel_rows);
  const std::vector<uint8_t> in_map = reference::block_map(mask, w, h, bw, bh);
  cl::Buffer in_blocks = upload(in_map);
  cl::Buffer out_blocks = filled_buffer<cl_uchar>(in_map.size());
  cl::set_args(k.get(), in, cl_int(w), cl_int(h), cl_int(threshold), cl_int(exact ? 1 : 0), out,
               skip ? in_blocks.get() : cl_mem(nullptr), skip ? out_blocks.get() : cl_mem(nullptr));
  launch_pixels(b.tuning, k.get(), w, h);
  std::vector<uint8_t> edges = download<uint8_t>(out, mask.size());
  if (skip) {
    std::vector<uint8_t> got = download<uint8_t>(out_blocks, in_map.size());
    for (auto &v : got) v = v != 0;
    CHECK(got == reference::block_map(edges, w, h, bw, bh));
  }
  return edges;
}

// Random blobs of both bits: mostly flat areas with edges between them,
// including areas that touch the borders.
std::vector<uint8_t> blob_mask(int w, int h, uint32_t seed, int blobs = 30) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ux(-5, w + 5), uy(-5, h + 5), ur(1, 12), bit(1, 3);
  std::vector<uint8_t> m(static_cast<size_t>(w) * h, 0);
  for (int i = 0; i < blobs; ++i) {
    int cx = ux(rng), cy = uy(rng), r = ur(rng), b = bit(rng);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
          m[static_cast<size_t>(y) * w + x] ^= b;
  }
  return m;
}

}  // namespace

TEST_CASE("sobel_edges equals the reference", "[kernels][sobel]") {
  struct Size {
    int w, h;
  };
  for (Size sz : {Size{130, 66}, Size{65, 33}, Size{3, 2}})
    for (bool exact : {false, true})
      for (int threshold : {0, 1, 32, 45, 64, 90, 128, 180, 255}) {
        INFO(sz.w << "x" << sz.h << " exact " << exact << " threshold " << threshold);
        auto blobs = blob_mask(sz.w, sz.h, 5 + threshold);
        auto want = reference::sobel(blobs, sz.w, sz.h, threshold, exact);
        for (const Build &b : builds()) {
          INFO(b.name);
          CHECK(run_sobel(b, blobs, sz.w, sz.h, threshold, exact) == want);
          CHECK(run_sobel(b, blobs, sz.w, sz.h, threshold, exact, false) == want);
        }
        // Random bits give every 3x3 configuration of both bits, so all
        // gradient values meet the threshold comparison.
        auto noise = random_bytes(static_cast<size_t>(sz.w) * sz.h, 6 + threshold);
        for (auto &b : noise) b &= 3;
        CHECK(run_sobel(builds()[0], noise, sz.w, sz.h, threshold, exact) ==
              reference::sobel(noise, sz.w, sz.h, threshold, exact));
      }
}

TEST_CASE("sobel_edges skips empty blocks exactly", "[kernels][sobel]") {
  // A few small blobs in a large frame, as robots on a floor: most blocks
  // are empty, and blobs straddle block borders in both directions.
  for (uint32_t seed : {1u, 2u, 3u, 4u}) {
    const int w = 301, h = 157;
    auto sparse = blob_mask(w, h, 40 + seed, 4);
    for (bool exact : {false, true}) {
      auto want = reference::sobel(sparse, w, h, 32, exact);
      for (const Build &b : builds()) {
        INFO(b.name << " seed " << seed << " exact " << exact);
        CHECK(run_sobel(b, sparse, w, h, 32, exact) == want);
      }
    }
  }
}

TEST_CASE("sobel_edges keeps only outlines of filled areas", "[kernels][sobel]") {
  const int w = 64, h = 40;
  auto edges = run_sobel(builds()[0], blob_mask(w, h, 99), w, h, 32, false);
  int set0 = 0, set1 = 0;
  for (uint8_t e : edges) set0 += e & 1, set1 += (e >> 1) & 1;
  CHECK(set0 > 0);
  CHECK(set1 > 0);
  CHECK(set0 < w * h / 2);
  // A uniform mask has no gradient anywhere, borders included.
  std::vector<uint8_t> flat(static_cast<size_t>(w) * h, 3);
  CHECK(run_sobel(builds()[0], flat, w, h, 1, true) == std::vector<uint8_t>(flat.size(), 0));
}
