// Helpers of the hardening tests: resident memory, small rendered scenes.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <vector>

#include "marker_renderer.hpp"
#include "scene_layout.hpp"
#include "scene_truth.hpp"

namespace hardening {

// Resident set size in bytes, from /proc/self/statm (Linux).
inline size_t rss_bytes() {
  long pages_total = 0, pages_resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
  std::fclose(f);
  return static_cast<size_t>(pages_resident) * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

struct Scene {
  mrt::render::RenderedFrame frame;
  mrt::tools::Truth truth;
};

// Robots only (no distractors, no touching pairs): what is found is then
// down to the tracker, not to the scene's traps.
inline Scene render_scene(int width, int height, int robots, uint64_t seed, double blue_fraction = 0.0) {
  mrt::render::LayoutSpec l;
  l.width = width;
  l.height = height;
  l.robots = robots;
  l.distractors = 0;
  l.touching_fraction = 0.0;
  l.across_seams = robots <= 64;  // seam slots run out long before 1000 robots
  l.blue_fraction = blue_fraction;
  l.seed = seed;
  mrt::render::SceneSpec spec = mrt::render::random_scene(l);
  spec.seed = seed;
  return Scene{mrt::render::render_scene(spec), mrt::render::truth_from_scene(spec)};
}

inline mrt::render::RenderedFrame render_robots(int width, int height, int robots, uint64_t seed) {
  return render_scene(width, height, robots, seed).frame;
}

}  // namespace hardening
