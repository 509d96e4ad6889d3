// libFuzzer target: the multi-robot filter through the public C API
// (mrt_filter_*), on fuzzed frames of poses, timestamps and parameters.
// Input: byte 0 picks parameters (bit 0: a short coast and ID memory, bit 1:
// confirm at once, bit 2: at most 4 tracks, bit 3: raw parameter bytes from
// the next 8 bytes); then frames, each: 1 byte pose count (mod 32), 2 bytes
// time step in 0.1 ms (0 is a non-increasing timestamp, to be refused),
// then 16 bytes per pose: x, y, heading as raw floats (NaN, inf, huge all
// reachable), id (int8), colour, confidence (byte / 200, so > 1 too), spare.
// The contract checked: no crash, every status is MRT_SUCCESS or one the
// call documents with a one-line message, a refused frame leaves the tracks
// as they were, and every track reported is finite (heading NaN only
// before one was measured), unique by number, visibility in 0..1 and
// count <= max_tracks.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "mrt/mrt.h"

namespace {

void check_message() {
  const char *m = mrt_last_error();
  if (!m || !*m || std::strchr(m, '\n')) std::abort();
}

std::vector<mrt_track> tracks_of(const mrt_filter *f, const mrt_filter_params &p) {
  size_t n = 0;
  if (mrt_filter_tracks(f, nullptr, 0, &n) != (n ? MRT_CAPACITY_TOO_SMALL : MRT_SUCCESS)) std::abort();
  if (n > p.max_tracks) std::abort();
  std::vector<mrt_track> out(n);
  size_t again = 0;
  if (mrt_filter_tracks(f, out.data(), out.size(), &again) != MRT_SUCCESS || again != n) std::abort();
  std::set<uint32_t> numbers;
  for (const mrt_track &t : out) {
    if (!numbers.insert(t.track).second) std::abort();
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.vx) || !std::isfinite(t.vy) ||
        !std::isfinite(t.omega) || std::isinf(t.heading))
      std::abort();
    if (!(t.visibility >= 0 && t.visibility <= 1)) std::abort();
    if (t.id < -1 || t.id > 127) std::abort();
  }
  return out;
}

bool same(const std::vector<mrt_track> &a, const std::vector<mrt_track> &b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1) return 0;
  size_t at = 0;
  const uint8_t mode = data[at++];
  mrt_filter_params p;
  mrt_filter_params_default(&p);
  if (mode & 1) p.coast_s = p.tentative_coast_s = p.id_memory_s = 0.01;
  if (mode & 2) p.confirm_hits = 1;
  if (mode & 4) p.max_tracks = 4;
  if ((mode & 8) && size >= at + 8) {
    double raw;
    std::memcpy(&raw, data + at, 8);
    at += 8;
    p.max_acceleration = raw;  // often refused: then the contract is the refusal
  }
  mrt_filter *f = nullptr;
  const mrt_status created = mrt_filter_create(&p, &f);
  if (created != MRT_SUCCESS) {
    if (created != MRT_INVALID_PARAMETER || f) std::abort();
    check_message();
    return 0;
  }
  double t = 0;
  std::vector<mrt_pose> poses;
  while (at + 3 <= size) {
    const size_t n = data[at] % 32;
    const unsigned step = unsigned(data[at + 1]) | unsigned(data[at + 2]) << 8;
    at += 3;
    poses.clear();
    for (size_t i = 0; i < n && at + 16 <= size; ++i, at += 16) {
      mrt_pose q{};
      std::memcpy(&q.x, data + at, 4);
      std::memcpy(&q.y, data + at + 4, 4);
      std::memcpy(&q.heading, data + at + 8, 4);
      q.id = int(int8_t(data[at + 12]));
      q.color = static_cast<mrt_color>(data[at + 13] % 3);  // 2 is no colour
      q.confidence = float(data[at + 14]) / 200.0f;
      q.radius = 13;
      poses.push_back(q);
    }
    const std::vector<mrt_track> before = tracks_of(f, p);
    const double next = t + step * 1e-4;
    const mrt_status s = mrt_filter_update(f, poses.data(), poses.size(), next);
    if (s == MRT_SUCCESS) {
      t = next;
      tracks_of(f, p);
    } else {
      if (s != MRT_INVALID_VALUE) std::abort();
      check_message();
      if (!same(before, tracks_of(f, p))) std::abort();
    }
  }
  mrt_filter_destroy(f);
  return 0;
}
