// The frames a set is timed on: rendered once, before any timing, with their
// ground truth in the tracker's id convention.
#pragma once

#include <cstdint>
#include <vector>

#include "bench_options.hpp"
#include "mrt/mrt.h"
#include "scene_spec.hpp"
#include "truth_json.hpp"

namespace mrt::bench {

struct BenchFrame {
  std::vector<uint8_t> mosaic;  // stride == width
  mrt::tools::Truth truth;      // ids 0..63 red, 64..127 blue, as mrt_pose reports them
};

struct FrameSet {
  SetSpec spec;
  int width = 0, height = 0;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  double radius_px = 13.0;
  std::vector<BenchFrame> frames;
  bool forced_seams = true;  // false when some frame's layout had to do without seam robots
  double render_s = 0;  // wall time spent rendering, reported so slow sets are explained
};

// `count` distinct scenes (seeds derived from `seed` and the set), rendered
// by mrt::render. Throws what the renderer throws for a set that cannot be laid out.
FrameSet render_frame_set(const SetSpec& spec, int count, unsigned long long seed);

// Tracker parameters matching the set: defaults plus size, pattern, radius, colours.
mrt_params params_for(const FrameSet& set);

}  // namespace mrt::bench
