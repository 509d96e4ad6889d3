// csw_votes launched as the tracker launches it, for the CSW and CHT kernel
// tests: the score buffer and score map kept or fresh, the scores read back.
#pragma once

#include <catch2/catch.hpp>

#include <vector>

#include "detect/circle_offsets.hpp"
#include "kernel_fixture.hpp"
#include "test_images.hpp"

namespace mrt::test {

// Score buffer and score map kept across launches, as the tracker keeps
// them (the map is the kernel's input too, kernels/prelude.cl). Fresh ones
// hold garbage and a map of non-zero bytes ("maybe set").
struct CswOutputs {
  cl::Buffer scores, blocks;
  CswOutputs(const Build &b, int w, int h, int num_colors)
      : scores(filled_buffer<cl_uchar>(size_t(w) * h * num_colors)),
        blocks(filled_buffer<cl_uchar>(((size_t(w) + b.tuning.pixel_vec - 1) / b.tuning.pixel_vec) *
                                       ((size_t(h) + b.tuning.pixel_rows - 1) / b.tuning.pixel_rows))) {}
};

// The arguments every csw_votes launch binds alike: the edge image, its
// size, the circle table and the number of colours.
inline void bind_csw_frame(cl::TypedKernel<cl::CswVotesArg> &k, const cl::Buffer &edges, int w, int h,
                           const cl::Buffer &table, const std::vector<cl_short2> &offsets, int num_colors) {
  using A = cl::CswVotesArg;
  k.set(A::edges, edges);
  k.set(A::width, cl_int(w));
  k.set(A::height, cl_int(h));
  k.set(A::offsets, table);
  k.set(A::n_points, cl_int(offsets.size()));
  k.set(A::num_colors, cl_int(num_colors));
}

// With skip = true the kernel gets the edges' block map (as sobel_edges
// makes it) and must give the same scores, skipping blocks with no edge in
// reach, and the block map of its scores.
inline std::vector<uint8_t> run_csw(const Build &b, const std::vector<uint8_t> &edges, int w, int h,
                                    const std::vector<cl_short2> &offsets, int num_colors, bool skip = true,
                                    CswOutputs *kept = nullptr) {
  size_t n = static_cast<size_t>(w) * h * num_colors;
  using A = cl::CswVotesArg;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(edges);
  cl::Buffer table = upload(offsets);
  CswOutputs fresh(b, w, h, num_colors);
  CswOutputs &o = kept ? *kept : fresh;
  const int bw = int(b.tuning.pixel_vec), bh = int(b.tuning.pixel_rows);
  cl::Buffer blocks = upload(reference::block_map(edges, w, h, bw, bh));
  bind_csw_frame(k, in, w, h, table, offsets, num_colors);
  k.set(A::scores, o.scores);
  k.set(A::edge_flags, skip ? blocks.get() : cl_mem(nullptr));
  k.set(A::score_flags, skip ? o.blocks.get() : cl_mem(nullptr));
  k.set(A::reach, cl_int(detect::max_offset(offsets)));
  // No list: the scores only.
  k.set(A::threshold, cl_int(1));
  k.set(A::capacity, cl_uint(0));
  k.set(A::counter, nullptr);
  k.set(A::list, nullptr);
  launch_pixels(b.tuning, k.get(), w, h);
  std::vector<uint8_t> scores = download<uint8_t>(o.scores, n);
  if (skip) {
    // Both planes' pixels count for a block.
    std::vector<uint8_t> merged(scores.begin(), scores.begin() + long(size_t(w) * h));
    if (num_colors == 2)
      for (size_t i = 0; i < merged.size(); ++i) merged[i] |= scores[size_t(w) * h + i];
    std::vector<uint8_t> got = download<uint8_t>(o.blocks, reference::block_map(merged, w, h, bw, bh).size());
    for (auto &v : got) v = v != 0;
    CHECK(got == reference::block_map(merged, w, h, bw, bh));
  }
  return scores;
}

}  // namespace mrt::test
