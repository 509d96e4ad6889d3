// Shared helpers of the decode tests: sample frames with their truth, and
// error statistics.
#ifndef MRT_TESTS_DECODE_TEST_SUPPORT_HPP
#define MRT_TESTS_DECODE_TEST_SUPPORT_HPP

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "decode/clustering.hpp"
#include "mrt/mrt.h"

namespace mrt_test {

// One centre candidate as the detector leaves it (votes as score, 0 red).
inline mrt::decode::Candidate candidate_at(int x, int y, int score = 10, int color = 0) {
  return mrt::decode::Candidate{static_cast<uint16_t>(x), static_cast<uint16_t>(y), static_cast<uint8_t>(score),
                                static_cast<uint8_t>(color)};
}

struct TruthRobot {
  int id;
  double x, y, heading;
  int color;  // 0 red, 1 blue
};

// An allocator whose value-initialisation leaves bytes as they are: a
// frame's buffer is read from its file straight after it is sized, and
// zeroing 4 MB first cost as many instructions as decoding 40 robots (a
// rep-stosb memset, which callgrind counts per byte, in the budget's count).
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

struct Frame {
  std::string name;
  int width = 0, height = 0;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  double radius = 13;
  std::vector<uint8_t, UninitialisedAllocator<uint8_t>> pixels;  // width * height
  std::vector<TruthRobot> robots;
};

// $MRT_TESTDATA, or the shared folder next to the source tree.
std::string testdata_dir();
// All frames NAME.pgm + NAME.json of one set, sorted by name; empty if missing.
std::vector<Frame> load_set(const std::string& set);

inline double wrap_angle(double a) { return std::remainder(a, 2 * M_PI); }

struct ErrorStats {
  int n = 0, id_ok = 0, found = 0;
  double pos2 = 0, head2 = 0, pos_max = 0, head_max = 0;
  void add(double dpos, double dhead_rad, bool id_good) {
    ++found;
    ++n;
    pos2 += dpos * dpos;
    const double dh = std::abs(wrap_angle(dhead_rad)) * 180 / M_PI;
    head2 += dh * dh;
    pos_max = std::max(pos_max, dpos);
    head_max = std::max(head_max, dh);
    id_ok += id_good;
  }
  double pos_rms() const { return n ? std::sqrt(pos2 / n) : 0; }
  double head_rms_deg() const { return n ? std::sqrt(head2 / n) : 0; }
  double id_rate() const { return n ? static_cast<double>(id_ok) / n : 0; }
};

// A one-candidate cluster at (x, y): where the decoder is asked to start.
inline mrt::decode::Cluster cluster_at(double x, double y, int color = 0) {
  mrt::decode::Cluster c;
  c.x = static_cast<float>(x);
  c.y = static_cast<float>(y);
  c.color = color;
  c.support = 1;
  c.score_sum = 1;
  return c;
}

}  // namespace mrt_test

#endif
