// Per-robot decode cost and accuracy on the shared sets: a driver for
// timing and callgrind, not a test. bench_decode [reps] [set...]
// Start points are the true centres moved by up to $MRT_BENCH_OFFSET R
// (default 0.3, the wide-search case; the detector's are ~0.05 R off).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "decode/pose_decoder.hpp"
#include "test_support.hpp"

using namespace mrt::decode;

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  std::vector<std::string> sets;
  for (int i = 2; i < argc; ++i) sets.push_back(argv[i]);
  if (sets.empty()) sets = {"small16", "arena64", "rggb-r17"};
  const char* spread_env = std::getenv("MRT_BENCH_OFFSET");
  const double spread = spread_env ? std::atof(spread_env) : 0.3;
  for (const std::string& set : sets) {
    const auto frames = mrt_test::load_set(set);
    mrt_test::ErrorStats st;
    int trials = 0, misses = 0;
    double secs = 0;
    std::mt19937 rng(1234);
    for (const auto& f : frames) {
      const MosaicSource src(f.pixels.data(), f.width, f.height, f.width);
      DecoderConfig cfg;
      cfg.radius_px = static_cast<float>(f.radius);
      cfg.bayer = f.bayer;
      std::uniform_real_distribution<double> off(-spread * f.radius, spread * f.radius);
      for (const auto& t : f.robots) {
        for (int k = 0; k < 4; ++k) {
          const double x = t.x + off(rng), y = t.y + off(rng);
          DecodedPose p;
          bool ok = false;
          timespec c0, c1;
          clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
          for (int r = 0; r < reps; ++r) ok = decode_pose(src, cfg, mrt_test::cluster_at(x, y), p);
          clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
          secs += (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
          trials += reps;
          if (!ok) {
            ++misses;
            continue;
          }
          st.add(std::hypot(p.x - t.x, p.y - t.y), p.heading - t.heading, p.id == t.id);
        }
      }
    }
    std::printf("%-9s decodes %5d misses %d pos RMS %.4f (max %.3f) head RMS %.3f deg (max %.2f) ID %.2f%% %.2f us/robot (thread CPU time)\n",
                set.c_str(), st.n + misses, misses, st.pos_rms(), st.pos_max, st.head_rms_deg(), st.head_max,
                100 * st.id_rate(), 1e6 * secs / std::max(1, trials));
  }
}
