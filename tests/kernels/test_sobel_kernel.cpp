// sobel_edges against the host reference, bit for bit.
#include <catch2/catch.hpp>

#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

// Output buffers kept across launches, as the tracker keeps them: the edge
// map is the kernel's input too (kernels/prelude.cl). Fresh ones hold
// garbage and a map of non-zero bytes ("maybe set").
struct SobelOutputs {
  cl::Buffer edges, blocks;
  SobelOutputs(size_t pixels, size_t blocks_n)
      : edges(filled_buffer<cl_uchar>(pixels)), blocks(filled_buffer<cl_uchar>(blocks_n)) {}
};

size_t block_count(const Build &b, int w, int h) {
  const size_t bw = b.tuning.pixel_vec, bh = b.tuning.pixel_rows;
  return ((size_t(w) + bw - 1) / bw) * ((size_t(h) + bh - 1) / bh);
}

// With skip = true the kernel gets the mask's block map (as segment_colors
// makes it) and must give the same edges, skipping empty blocks, and the
// block map of its own edges.
std::vector<uint8_t> run_sobel(const Build &b, const std::vector<uint8_t> &mask, int w, int h,
                               int threshold, bool exact, bool skip = true, SobelOutputs *kept = nullptr) {
  using A = cl::SobelEdgesArg;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(mask);
  const int bw = int(b.tuning.pixel_vec), bh = int(b.tuning.pixel_rows);
  const std::vector<uint8_t> in_map = reference::block_map(mask, w, h, bw, bh);
  cl::Buffer in_blocks = upload(in_map);
  SobelOutputs fresh(mask.size(), in_map.size());
  SobelOutputs &o = kept ? *kept : fresh;
  cl::Buffer &out = o.edges, &out_blocks = o.blocks;
  k.set(A::mask, in);
  k.set(A::width, cl_int(w));
  k.set(A::height, cl_int(h));
  k.set(A::threshold, cl_int(threshold));
  k.set(A::exact, cl_int(exact ? 1 : 0));
  k.set(A::edges, out);
  k.set(A::mask_flags, skip ? in_blocks.get() : cl_mem(nullptr));
  k.set(A::edge_flags, skip ? out_blocks.get() : cl_mem(nullptr));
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

TEST_CASE("sobel_edges on kept buffers rewrites only what changed", "[kernels][sobel]") {
  // Frame after frame on the same edge buffer and map: blocks emptied since
  // the last launch must be cleared, blocks empty in both are not stored,
  // and each launch must still give the whole reference output.
  const int w = 301, h = 157;
  const std::vector<uint8_t> empty(size_t(w) * h, 0);
  const std::vector<std::vector<uint8_t>> frames = {blob_mask(w, h, 50, 4), blob_mask(w, h, 51, 4),
                                                    blob_mask(w, h, 51, 4), empty,
                                                    blob_mask(w, h, 52, 30), blob_mask(w, h, 50, 4)};
  for (const Build &b : builds()) {
    SobelOutputs kept(empty.size(), block_count(b, w, h));
    for (size_t i = 0; i < frames.size(); ++i) {
      INFO(b.name << " frame " << i);
      CHECK(run_sobel(b, frames[i], w, h, 32, false, true, &kept) == reference::sobel(frames[i], w, h, 32, false));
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
