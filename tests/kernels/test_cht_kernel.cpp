// cht_votes: the tile-local Hough voting must give exactly the CSW score map
// (same offset table), and the voting reference.
#include <catch2/catch.hpp>

#include "csw_launch.hpp"
#include "detect/circle_offsets.hpp"
#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

std::vector<uint8_t> run_cht(const Build &b, const std::vector<uint8_t> &edges, int w, int h,
                             const std::vector<cl_short2> &offsets, int num_colors) {
  using A = cl::ChtVotesArg;
  const size_t n = static_cast<size_t>(w) * h * num_colors;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(edges);
  cl::Buffer table = upload(offsets);
  cl::Buffer out = filled_buffer<cl_uchar>(n);
  k.set(A::edges, in);
  k.set(A::width, cl_int(w));
  k.set(A::height, cl_int(h));
  k.set(A::offsets, table);
  k.set(A::n_points, cl_int(offsets.size()));
  k.set(A::max_offset, cl_int(detect::max_offset(offsets)));
  k.set(A::num_colors, cl_int(num_colors));
  k.set(A::scores, out);
  const cl::DeviceTuning &t = b.tuning;
  size_t tiles =
      ((w + t.cht_tile_x - 1) / t.cht_tile_x) * ((h + t.cht_tile_y - 1) / t.cht_tile_y);
  size_t global = tiles * t.cht_local, local = t.cht_local;
  launch(k.get(), 1, &global, &local);
  return download<uint8_t>(out, n);
}

}  // namespace

TEST_CASE("cht_votes equals csw_votes and the voting reference", "[kernels][cht]") {
  struct Size {
    int w, h;
  };
  // Sizes off the tile grid, smaller than one tile, and smaller than the
  // circle itself.
  for (Size sz : {Size{130, 66}, Size{200, 97}, Size{20, 17}, Size{8, 6}})
    for (int points : {16, 32})
      for (float radius : {3.0f, 6.0f, 13.0f})
        for (int num_colors : {1, 2}) {
          INFO(sz.w << "x" << sz.h << " points " << points << " radius " << radius << " colours "
                    << num_colors);
          auto offsets = detect::circle_offsets(radius, points);
          auto rings = ring_edges(sz.w, sz.h, radius, num_colors, 5);
          auto want = reference::cht(rings, sz.w, sz.h, to_reference(offsets), num_colors);
          // Dense edges: many votes per cell, contended local atomics.
          auto dense = random_edges(sz.w, sz.h, 60, num_colors, 6);
          for (const Build &b : builds()) {
            INFO(b.name);
            auto cht = run_cht(b, rings, sz.w, sz.h, offsets, num_colors);
            CHECK(cht == run_csw(b, rings, sz.w, sz.h, offsets, num_colors));
            CHECK(cht == want);
            CHECK(run_cht(b, dense, sz.w, sz.h, offsets, num_colors) ==
                  run_csw(b, dense, sz.w, sz.h, offsets, num_colors));
          }
        }
}

TEST_CASE("reference CHT equals reference CSW", "[kernels][cht][reference]") {
  const int w = 70, h = 45;
  auto offsets = to_reference(detect::circle_offsets(6.0f, 16));
  auto edges = random_edges(w, h, 20, 2, 7);
  CHECK(reference::cht(edges, w, h, offsets, 2) == reference::csw(edges, w, h, offsets, 2));
}
