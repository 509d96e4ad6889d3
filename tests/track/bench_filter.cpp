// Not a test: the filter's time per frame (mrt_filter_update plus
// mrt_filter_tracks) on the synthetic world tiled 2 x 2 (256 robots on
// 4096 x 4096 px) with the usual faults, frames made beforehand so only the
// filter is timed. Issue 13's target: <= 0.1 ms per frame at 256 robots.
//
//   bench_filter [FRAMES [TILES_X TILES_Y]]   (default 1000 2 2)
//
// Prints one JSON line: robots, frames, mean / median / p99 ms per frame,
// and a digest of every frame's tracks (FNV-1a of the mrt_track bytes,
// outside the timed part): a speed-up that leaves it unchanged changes no
// output of the filter.
// Under callgrind (valgrind --tool=callgrind bench_filter 100) it gives
// instruction counts that do not drift with the machine's load.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "detection_stream.hpp"
#include "mrt/mrt.h"
#include "synthetic_world.hpp"

using namespace mrt::track::testing;

int main(int argc, char **argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int tiles_x = argc > 3 ? std::atoi(argv[2]) : 2, tiles_y = argc > 3 ? std::atoi(argv[3]) : 2;
  if (frames < 1 || tiles_x < 1 || tiles_y < 1) {
    std::fprintf(stderr, "usage: bench_filter [FRAMES [TILES_X TILES_Y]]\n");
    return 2;
  }
  SyntheticWorld world(tiles_x, tiles_y);
  StreamFaults faults;
  DetectionStream stream(faults, 7);
  std::vector<std::vector<mrt_pose>> posed;
  std::vector<double> errors;
  for (int f = 0; f < frames; ++f) posed.push_back(stream.detect(world.at(f / 30.0), f / 30.0, errors));

  mrt_filter_params params;
  mrt_filter_params_default(&params);
  mrt_filter *filter = nullptr;
  if (mrt_filter_create(&params, &filter) != MRT_SUCCESS) {
    std::fprintf(stderr, "bench_filter: %s\n", mrt_last_error());
    return 1;
  }
  std::vector<mrt_track> tracks(4096);
  // Wall time and this thread's CPU time: a shared machine preempts the
  // bench for whole scheduler slices (4 ms), which CPU time leaves out.
  std::vector<double> ms, cpu_ms;
  size_t last_count = 0;
  uint64_t digest = 1469598103934665603ull;
  auto thread_ms = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
  };
  for (int f = 0; f < frames; ++f) {
    const double c0 = thread_ms();
    const auto t0 = std::chrono::steady_clock::now();
    if (mrt_filter_update(filter, posed[size_t(f)].data(), posed[size_t(f)].size(), f / 30.0) != MRT_SUCCESS ||
        mrt_filter_tracks(filter, tracks.data(), tracks.size(), &last_count) != MRT_SUCCESS) {
      std::fprintf(stderr, "bench_filter: %s\n", mrt_last_error());
      return 1;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu_ms.push_back(thread_ms() - c0);
    const auto *bytes = reinterpret_cast<const unsigned char *>(tracks.data());
    for (size_t b = 0; b < last_count * sizeof(mrt_track); ++b) digest = (digest ^ bytes[b]) * 1099511628211ull;
  }
  mrt_filter_destroy(filter);
  if (std::getenv("BENCH_FILTER_SLOW"))
    for (int f = 0; f < frames; ++f)
      if (ms[size_t(f)] > 1) std::fprintf(stderr, "frame %d: %.3f ms\n", f, ms[size_t(f)]);
  auto mean = [](const std::vector<double> &v) {
    double sum = 0;
    for (double m : v) sum += m;
    return sum / double(v.size());
  };
  auto at = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
  };
  std::printf("{\"robots\": %d, \"frames\": %d, \"tracks_at_end\": %zu, \"filter_ms_mean\": %.4f, "
              "\"filter_ms_median\": %.4f, \"filter_ms_p99\": %.4f, \"filter_cpu_ms_mean\": %.4f, "
              "\"filter_cpu_ms_median\": %.4f, \"filter_cpu_ms_p99\": %.4f, \"filter_cpu_ms_max\": %.4f, "
              "\"tracks_digest\": \"%016llx\"}\n",
              world.robots(), frames, last_count, mean(ms), at(ms, 0.5), at(ms, 0.99), mean(cpu_ms),
              at(cpu_ms, 0.5), at(cpu_ms, 0.99), at(cpu_ms, 1.0), static_cast<unsigned long long>(digest));
  return 0;
}
