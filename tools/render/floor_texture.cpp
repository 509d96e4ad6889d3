#include "floor_texture.hpp"

#include <cmath>

#include "rng.hpp"

namespace mrt::render {
namespace {

// Adds amp * value noise with `cell`-px cells; lattice values in [-1, 1],
// interpolated with a smoothstep so no grid lines show.
void add_octave(std::vector<float>& out, int w, int h, int cell, float amp, Rng& rng) {
  const int gw = w / cell + 2, gh = h / cell + 2;
  std::vector<float> grid(static_cast<size_t>(gw) * gh);
  for (float& g : grid) g = static_cast<float>(rng.uniform(-1.0, 1.0));
  std::vector<int> x0(w);
  std::vector<float> fx(w);
  for (int x = 0; x < w; ++x) {
    float t = static_cast<float>(x) / cell;
    x0[x] = static_cast<int>(t);
    float f = t - x0[x];
    fx[x] = f * f * (3 - 2 * f);
  }
  for (int y = 0; y < h; ++y) {
    float t = static_cast<float>(y) / cell;
    int y0 = static_cast<int>(t);
    float f = t - y0;
    float fy = f * f * (3 - 2 * f);
    const float* g0 = &grid[static_cast<size_t>(y0) * gw];
    const float* g1 = g0 + gw;
    float* row = &out[static_cast<size_t>(y) * w];
    for (int x = 0; x < w; ++x) {
      int i = x0[x];
      float top = g0[i] + (g0[i + 1] - g0[i]) * fx[x];
      float bot = g1[i] + (g1[i + 1] - g1[i]) * fx[x];
      row[x] += amp * (top + (bot - top) * fy);
    }
  }
}

}  // namespace

void fill_floor(std::vector<float>& out, int width, int height, double level, double amplitude,
                uint64_t seed) {
  out.assign(static_cast<size_t>(width) * height, static_cast<float>(level));
  if (amplitude == 0) return;
  Rng rng(seed ^ 0xF1008F1008ull);
  add_octave(out, width, height, 48, static_cast<float>(0.65 * amplitude), rng);
  add_octave(out, width, height, 11, static_cast<float>(0.35 * amplitude), rng);
}

}  // namespace mrt::render
