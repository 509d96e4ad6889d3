// compact_candidates: the exact set of candidates, the counter, and
// saturation without writing past the capacity.
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

struct Compacted {
  cl_uint counter;
  std::vector<reference::Candidate> entries;  // sorted
  std::vector<cl_uint2> raw;                  // capacity + guard entries, as left
};

const size_t kGuard = 64;

Compacted run_compact(const Build &b, const std::vector<uint8_t> &scores, int w, int h,
                      int num_colors, int threshold, cl_uint capacity, size_t groups) {
  using A = cl::CompactCandidatesArg;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(scores);
  cl::Buffer counter = upload(std::vector<cl_uint>{0});
  cl::Buffer list = filled_buffer<cl_uint2>(capacity + kGuard, 0xFF);
  k.set(A::scores, in);
  k.set(A::width, cl_int(w));
  k.set(A::height, cl_int(h));
  k.set(A::num_colors, cl_int(num_colors));
  k.set(A::threshold, cl_int(threshold));
  k.set(A::capacity, capacity);
  k.set(A::counter, counter);
  k.set(A::list, list);
  size_t local = b.tuning.compact_local, global = groups * local;
  launch(k.get(), 1, &global, &local);
  Compacted out;
  out.counter = download<cl_uint>(counter, 1)[0];
  out.raw = download<cl_uint2>(list, capacity + kGuard);
  size_t written = std::min<size_t>(out.counter, capacity);
  for (size_t i = 0; i < written; ++i) {
    const cl_uint2 &e = out.raw[i];
    out.entries.push_back(
        {int(e.s[0] & 0xffff), int(e.s[0] >> 16), int(e.s[1] & 0xff), int(e.s[1] >> 8)});
  }
  std::sort(out.entries.begin(), out.entries.end());
  return out;
}

// Sparse high scores in a field of low ones, like a score map.
std::vector<uint8_t> score_map(int w, int h, int num_colors, uint32_t seed) {
  auto s = random_bytes(static_cast<size_t>(w) * h * num_colors, seed);
  for (auto &v : s) v = v < 250 ? v % 12 : static_cast<uint8_t>(v - 240);  // 10..15 rare
  return s;
}

bool guard_intact(const Compacted &c, cl_uint capacity) {
  for (size_t i = capacity; i < c.raw.size(); ++i)
    if (c.raw[i].s[0] != 0xFFFFFFFFu || c.raw[i].s[1] != 0xFFFFFFFFu) return false;
  return true;
}

}  // namespace

TEST_CASE("compact_candidates lists exactly the scores above threshold", "[kernels][compact]") {
  struct Size {
    int w, h;
  };
  for (Size sz : {Size{130, 66}, Size{1024, 9}, Size{7, 3}})
    for (int num_colors : {1, 2})
      for (int threshold : {10, 13, 5})
        for (size_t groups : {size_t(1), size_t(3), size_t(40)}) {
          INFO(sz.w << "x" << sz.h << " colours " << num_colors << " threshold " << threshold
                    << " groups " << groups);
          auto scores = score_map(sz.w, sz.h, num_colors, 17 + threshold);
          auto want = reference::compact(scores, sz.w, sz.h, num_colors, threshold);
          const cl_uint capacity = 1u << 16;
          for (const Build &b : builds()) {
            INFO(b.name);
            Compacted got =
                run_compact(b, scores, sz.w, sz.h, num_colors, threshold, capacity, groups);
            CHECK(got.counter == want.size());
            CHECK(got.entries == want);
            CHECK(guard_intact(got, capacity));
          }
        }
}

TEST_CASE("compact_candidates saturates without overflowing", "[kernels][compact]") {
  const int w = 130, h = 66;
  auto scores = score_map(w, h, 2, 3);
  auto want = reference::compact(scores, w, h, 2, 5);
  REQUIRE(want.size() > 100);
  for (size_t groups : {size_t(1), size_t(7), size_t(64)})
    for (cl_uint capacity : {cl_uint(0), cl_uint(1), cl_uint(want.size() / 3),
                             cl_uint(want.size() - 1), cl_uint(want.size())}) {
      INFO("capacity " << capacity << " of " << want.size() << ", groups " << groups);
      Compacted got = run_compact(builds()[0], scores, w, h, 2, 5, capacity, groups);
      CHECK(got.counter == want.size());  // counts past the capacity too
      CHECK(got.entries.size() == capacity);
      CHECK(guard_intact(got, capacity));
      // What was kept is a duplicate-free part of the true set.
      CHECK(std::adjacent_find(got.entries.begin(), got.entries.end()) == got.entries.end());
      CHECK(std::includes(want.begin(), want.end(), got.entries.begin(), got.entries.end()));
    }
}

TEST_CASE("compact_candidates finds nothing in an empty map", "[kernels][compact]") {
  std::vector<uint8_t> zeros(64 * 32, 0);
  Compacted got = run_compact(builds()[0], zeros, 64, 32, 1, 1, 16, 4);
  CHECK(got.counter == 0);
  CHECK(guard_intact(got, 0));
}
