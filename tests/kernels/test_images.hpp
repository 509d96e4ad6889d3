// Synthetic inputs for the kernel tests: random data and marker-like rings,
// mosaicked with any Bayer pattern.
#pragma once

#include <CL/cl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "mrt/mrt.h"
#include "reference_kernels.hpp"

namespace mrt::test {

inline std::vector<uint8_t> random_bytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<uint8_t> out(n);
  for (auto &b : out) b = static_cast<uint8_t>(byte(rng));
  return out;
}

struct Ring {
  double x, y, radius;
  reference::Rgb color;
};

// Noisy grey-brown floor with rings (annulus 0.84 R..R of the ring colour
// around a white disc), as on the markers, plus a filled red blob that only
// its outline should survive from.
inline std::vector<reference::Rgb> ring_image(int w, int h, const std::vector<Ring> &rings,
                                              uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  std::vector<reference::Rgb> img(static_cast<size_t>(w) * h);
  auto clamp8 = [](double v) { return static_cast<int>(std::clamp(std::lround(v), 0L, 255L)); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double r = 110, g = 100, b = 90;
      if (std::hypot(x - 0.8 * w, y - 0.3 * h) < 0.12 * std::min(w, h)) r = 210, g = 45, b = 40;
      for (const Ring &ring : rings) {
        double d = std::hypot(x - ring.x, y - ring.y);
        if (d <= ring.radius && d >= 0.84 * ring.radius)
          r = ring.color.r, g = ring.color.g, b = ring.color.b;
        else if (d < 0.84 * ring.radius)
          r = g = b = 235;
      }
      img[static_cast<size_t>(y) * w + x] = {clamp8(r + noise(rng)), clamp8(g + noise(rng)),
                                             clamp8(b + noise(rng))};
    }
  return img;
}

// Keeps the channel of each site; the stride padding is random bytes that
// must never be read as pixels.
inline std::vector<uint8_t> mosaic(const std::vector<reference::Rgb> &img, int w, int h, int stride,
                                   mrt_bayer bayer, uint32_t seed) {
  std::vector<uint8_t> out = random_bytes(static_cast<size_t>(stride) * h, seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const reference::Rgb &c = img[static_cast<size_t>(y) * w + x];
      char site = reference::bayer_color(bayer, x, y);
      out[static_cast<size_t>(y) * stride + x] = static_cast<uint8_t>(site == 'R'   ? c.r
                                                                      : site == 'G' ? c.g
                                                                                    : c.b);
    }
  return out;
}

inline std::vector<Ring> some_rings(int w, int h, double radius, uint32_t seed) {
  const reference::Rgb red{220, 40, 40}, blue{40, 60, 220};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-radius, w + radius), uy(-radius, h + radius);
  std::vector<Ring> rings;
  // Some cut by the borders on purpose: ux, uy reach past the frame.
  for (int i = 0; i < 8; ++i) rings.push_back({ux(rng), uy(rng), radius, i % 2 ? blue : red});
  return rings;
}

inline const mrt_hsv_range kRed = {170, 10, 90, 255, 60, 255};
inline const mrt_hsv_range kBlue = {100, 130, 90, 255, 60, 255};

inline cl_uint pack_lo(const mrt_hsv_range &r) {
  return r.h_low | (cl_uint(r.s_low) << 8) | (cl_uint(r.v_low) << 16);
}
inline cl_uint pack_hi(const mrt_hsv_range &r) {
  return r.h_high | (cl_uint(r.s_high) << 8) | (cl_uint(r.v_high) << 16);
}

inline std::vector<reference::Offset> to_reference(const std::vector<cl_short2> &offsets) {
  std::vector<reference::Offset> out;
  for (const cl_short2 &o : offsets) out.push_back({o.s[0], o.s[1]});
  return out;
}

// Edge bits of both colours the way the pipeline makes them: segment and
// Sobel (reference) of a ring frame.
inline std::vector<uint8_t> ring_edges(int w, int h, double radius, int num_colors, uint32_t seed) {
  auto img = ring_image(w, h, some_rings(w, h, radius, seed), seed + 1);
  auto m = mosaic(img, w, h, w, MRT_BAYER_GRBG, seed + 2);
  const mrt_hsv_range ranges[2] = {kRed, kBlue};
  auto mask = reference::segment(m, w, w, h, MRT_BAYER_GRBG, 1, ranges, num_colors);
  return reference::sobel(mask, w, h, 32, false);
}

// Random edge bits, about `percent` % of pixels set per colour.
inline std::vector<uint8_t> random_edges(int w, int h, int percent, int num_colors, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pct(0, 99);
  std::vector<uint8_t> out(static_cast<size_t>(w) * h);
  for (auto &e : out)
    for (int c = 0; c < num_colors; ++c)
      if (pct(rng) < percent) e |= static_cast<uint8_t>(1 << c);
  return out;
}

}  // namespace mrt::test
