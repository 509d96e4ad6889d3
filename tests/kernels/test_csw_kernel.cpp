// csw_votes against the host reference, for the circle tables the tracker
// uses (16 and 32 points, several radii).
#include <algorithm>
#include <catch2/catch.hpp>

#include "csw_launch.hpp"
#include "detect/circle_offsets.hpp"
#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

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

TEST_CASE("csw_votes on kept buffers rewrites only what changed", "[kernels][csw]") {
  // Frame after frame on the same score buffer and map: scores of blocks
  // that lost their rings must be cleared, each launch gives the whole
  // reference output.
  const int w = 150, h = 70;
  auto offsets = detect::circle_offsets(6.0f, 16);
  auto ref_offsets = to_reference(offsets);
  for (int num_colors : {1, 2}) {
    const std::vector<uint8_t> none(size_t(w) * h, 0);
    const std::vector<std::vector<uint8_t>> frames = {
        ring_edges(w, h, 6.0, num_colors, 11), ring_edges(w, h, 6.0, num_colors, 12),
        ring_edges(w, h, 6.0, num_colors, 12), none, random_edges(w, h, 20, num_colors, 13),
        ring_edges(w, h, 6.0, num_colors, 11)};
    for (const Build &b : builds()) {
      CswOutputs kept(b, w, h, num_colors);
      for (size_t i = 0; i < frames.size(); ++i) {
        INFO(b.name << " colours " << num_colors << " frame " << i);
        CHECK(run_csw(b, frames[i], w, h, offsets, num_colors, true, &kept) ==
              reference::csw(frames[i], w, h, ref_offsets, num_colors));
      }
    }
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

namespace {

struct FusedList {
  cl_uint counter;
  std::vector<reference::Candidate> entries;  // sorted
  bool guard_intact = true;
};

// csw_votes with its compaction on (counter and list given), against the
// reference compaction of the reference scores.
FusedList run_csw_compact(const Build &b, const std::vector<uint8_t> &edges, int w, int h,
                          const std::vector<cl_short2> &offsets, int num_colors, int threshold,
                          cl_uint capacity) {
  const size_t guard = 64;
  using A = cl::CswVotesArg;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(edges);
  cl::Buffer table = upload(offsets);
  cl::Buffer out = filled_buffer<cl_uchar>(static_cast<size_t>(w) * h * num_colors);
  cl::Buffer blocks = upload(reference::block_map(edges, w, h, int(b.tuning.pixel_vec), int(b.tuning.pixel_rows)));
  CswOutputs kept(b, w, h, num_colors);
  cl::Buffer counter = upload(std::vector<cl_uint>{0});
  cl::Buffer list = filled_buffer<cl_uint2>(capacity + guard, 0xFF);
  bind_csw_frame(k, in, w, h, table, offsets, num_colors);
  k.set(A::scores, out);
  k.set(A::edge_flags, blocks);
  k.set(A::score_flags, kept.blocks);
  k.set(A::reach, cl_int(detect::max_offset(offsets)));
  k.set(A::threshold, cl_int(threshold));
  k.set(A::capacity, capacity);
  k.set(A::counter, counter);
  k.set(A::list, list);
  launch_pixels(b.tuning, k.get(), w, h);
  FusedList r;
  r.counter = download<cl_uint>(counter, 1)[0];
  const auto raw = download<cl_uint2>(list, capacity + guard);
  for (size_t i = 0; i < std::min<size_t>(r.counter, capacity); ++i)
    r.entries.push_back({int(raw[i].s[0] & 0xffff), int(raw[i].s[0] >> 16), int(raw[i].s[1] & 0xff),
                         int(raw[i].s[1] >> 8)});
  for (size_t i = capacity; i < raw.size(); ++i)
    r.guard_intact = r.guard_intact && raw[i].s[0] == 0xFFFFFFFFu && raw[i].s[1] == 0xFFFFFFFFu;
  std::sort(r.entries.begin(), r.entries.end());
  return r;
}

}  // namespace

TEST_CASE("csw_votes compacts its scores like compact_candidates", "[kernels][csw][compact]") {
  struct Size {
    int w, h;
  };
  for (Size sz : {Size{130, 66}, Size{301, 157}, Size{20, 17}})
    for (int num_colors : {1, 2})
      for (int threshold : {10, 6, 0}) {
        INFO(sz.w << "x" << sz.h << " colours " << num_colors << " threshold " << threshold);
        auto offsets = detect::circle_offsets(6.5f, 16);
        auto rings = ring_edges(sz.w, sz.h, 6.5f, num_colors, 7);
        auto want = reference::compact(reference::csw(rings, sz.w, sz.h, to_reference(offsets), num_colors), sz.w,
                                       sz.h, num_colors, threshold);
        for (const Build &b : builds()) {
          INFO(b.name);
          FusedList got = run_csw_compact(b, rings, sz.w, sz.h, offsets, num_colors, threshold, 1u << 20);
          CHECK(got.counter == want.size());
          CHECK(got.entries == want);
          CHECK(got.guard_intact);
        }
      }
}

TEST_CASE("csw_votes' compaction saturates without overflowing", "[kernels][csw][compact]") {
  const int w = 130, h = 66;
  auto offsets = detect::circle_offsets(3.0f, 16);
  auto noise = random_edges(w, h, 30, 2, 11);
  auto want = reference::compact(reference::csw(noise, w, h, to_reference(offsets), 2), w, h, 2, 5);
  REQUIRE(want.size() > 100);
  for (cl_uint capacity : {cl_uint(0), cl_uint(1), cl_uint(want.size() / 3), cl_uint(want.size())}) {
    INFO("capacity " << capacity << " of " << want.size());
    FusedList got = run_csw_compact(builds()[0], noise, w, h, offsets, 2, 5, capacity);
    CHECK(got.counter == want.size());
    CHECK(got.entries.size() == capacity);
    CHECK(got.guard_intact);
    CHECK(std::adjacent_find(got.entries.begin(), got.entries.end()) == got.entries.end());
    CHECK(std::includes(want.begin(), want.end(), got.entries.begin(), got.entries.end()));
  }
}
