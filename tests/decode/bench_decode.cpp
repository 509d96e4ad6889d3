// Per-robot decode cost and accuracy on the shared sets: a driver for
// timing and callgrind, not a test. bench_decode [reps] [set...]
// Start points are the true centres moved by up to $MRT_BENCH_OFFSET R
// (default 0.3, the wide-search case; the detector's are ~0.05 R off).
// With $MRT_BENCH_CLUSTERS (a file of "x y colour" lines, a "frame" line
// before each frame's, as the tracker clustered them) those clusters are
// decoded instead, rejected ones included: the cost of clutter.
// With $MRT_BENCH_DUMP every decode's outcome is appended to that file, to
// compare two builds decode by decode.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "decode/pose_decoder.hpp"
#include "test_support.hpp"

using namespace mrt::decode;

namespace {

struct Start {
  double x = 0, y = 0;
  int color = 0;
  const mrt_test::TruthRobot* truth = nullptr;  // the robot it was offset from, if any
};

// Frames' starts of a cluster file, in frame order.
std::vector<std::vector<Start>> read_clusters(const char* path) {
  std::vector<std::vector<Start>> frames;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("frame", 0) == 0) {
      frames.emplace_back();
      continue;
    }
    std::istringstream fields(line);
    Start s;
    if (frames.empty() || !(fields >> s.x >> s.y >> s.color)) continue;
    frames.back().push_back(s);
  }
  return frames;
}

// One decode's outcome, to the digits two builds should agree to.
void dump(FILE* f, const std::string& frame, double x, double y, bool ok, const DecodedPose& p,
          const DecodeDiagnostics& d) {
  if (!f) return;
  if (ok)
    std::fprintf(f, "%s %.3f %.3f ok %.4f %.4f %.4f %d %.4f %.3f\n", frame.c_str(), x, y, p.x, p.y, p.heading,
                 p.id, p.radius, p.confidence);
  else
    std::fprintf(f, "%s %.3f %.3f reject %d %.4f %.4f %.4f\n", frame.c_str(), x, y, static_cast<int>(d.reason),
                 d.x, d.y, d.radius);
}

double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  std::vector<std::string> sets;
  for (int i = 2; i < argc; ++i) sets.push_back(argv[i]);
  if (sets.empty()) sets = {"small16", "arena64", "rggb-r17"};
  const char* spread_env = std::getenv("MRT_BENCH_OFFSET");
  const double spread = spread_env ? std::atof(spread_env) : 0.3;
  const char* clusters_env = std::getenv("MRT_BENCH_CLUSTERS");
  const auto clusters = clusters_env ? read_clusters(clusters_env) : std::vector<std::vector<Start>>{};
  const char* dump_env = std::getenv("MRT_BENCH_DUMP");
  FILE* dump_file = dump_env ? std::fopen(dump_env, "a") : nullptr;
  for (const std::string& set : sets) {
    const auto frames = mrt_test::load_set(set);
    mrt_test::ErrorStats st;
    int trials = 0, misses = 0, strays = 0;  // strays: accepted, but on no robot
    double secs = 0;
    std::mt19937 rng(1234);
    for (size_t fi = 0; fi < frames.size(); ++fi) {
      const auto& f = frames[fi];
      const MosaicSource src(f.pixels.data(), f.width, f.height, f.width);
      DecoderConfig cfg;
      cfg.radius_px = static_cast<float>(f.radius);
      cfg.bayer = f.bayer;
      // Truth robots from offset starts, or the tracker's own clusters.
      std::vector<Start> starts;
      if (clusters_env) {
        if (fi < clusters.size()) starts = clusters[fi];
      } else {
        std::uniform_real_distribution<double> off(-spread * f.radius, spread * f.radius);
        for (const auto& t : f.robots)
          for (int k = 0; k < 4; ++k) starts.push_back({t.x + off(rng), t.y + off(rng), t.color, &t});
      }
      for (const Start& s : starts) {
        DecodedPose p;
        DecodeDiagnostics diag;
        bool ok = false;
        const double t0 = thread_seconds();
        for (int r = 0; r < reps; ++r) ok = decode_pose(src, cfg, mrt_test::cluster_at(s.x, s.y, s.color), p, &diag);
        secs += thread_seconds() - t0;
        trials += reps;
        dump(dump_file, f.name, s.x, s.y, ok, p, diag);
        if (!ok) {
          ++misses;
          continue;
        }
        // A cluster's pose against the truth robot nearest to it.
        const mrt_test::TruthRobot* truth = s.truth;
        for (const auto& t : f.robots)
          if (!s.truth && (!truth || std::hypot(p.x - t.x, p.y - t.y) < std::hypot(p.x - truth->x, p.y - truth->y)))
            truth = &t;
        if (!truth || (!s.truth && std::hypot(p.x - truth->x, p.y - truth->y) > 0.5 * f.radius)) {
          ++strays;
          continue;
        }
        st.add(std::hypot(p.x - truth->x, p.y - truth->y), p.heading - truth->heading, p.id == truth->id);
      }
    }
    std::printf("%-9s decodes %5d misses %d strays %d pos RMS %.4f (max %.3f) head RMS %.3f deg (max %.2f) ID %.2f%% %.2f us/robot (thread CPU time)\n",
                set.c_str(), st.n + misses + strays, misses, strays, st.pos_rms(), st.pos_max, st.head_rms_deg(), st.head_max,
                100 * st.id_rate(), 1e6 * secs / std::max(1, trials));
  }
  if (dump_file) std::fclose(dump_file);
}
