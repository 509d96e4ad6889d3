// Measuring rendered mosaics the way a simple tracker would, without the
// renderer's own geometry: a 3x3 demosaic, the moments of a ring's redness
// and the direction of the pentagon. The optics tests compare these with
// what the truth and the formulas of the "Real optics" issue say.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "marker_renderer.hpp"

namespace mrt_test {

// The optics tests' blur: 2 px band-limits edges below the mosaic's
// sampling, so the moments measured here do not alias.
inline constexpr double kBandLimitingBlurPx = 2.0;

// A w x h scene with no noise, floor texture or light gradient, blurred by
// blur_sigma px (kBandLimitingBlurPx for the optics tests, 0 for geometry).
inline mrt::render::SceneSpec clean_scene(int w, int h, double blur_sigma) {
  mrt::render::SceneSpec s;
  s.width = w;
  s.height = h;
  s.noise_sigma = 0;
  s.blur_sigma = blur_sigma;
  s.floor_texture = 0;
  s.light_gradient = 0;
  return s;
}

// Each channel at each pixel: the mean of that channel's sites in the 3x3
// neighbourhood. Symmetric about the pixel, so it moves nothing.
class Demosaic {
 public:
  Demosaic(const mrt::render::RenderedFrame& f, mrt_bayer bayer)
      : w_(f.width), h_(f.height), rgb_(static_cast<size_t>(3) * w_ * h_) {
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        double sum[3] = {0, 0, 0};
        int n[3] = {0, 0, 0};
        for (int j = std::max(0, y - 1); j <= std::min(h_ - 1, y + 1); ++j)
          for (int i = std::max(0, x - 1); i <= std::min(w_ - 1, x + 1); ++i) {
            int c = mrt::render::bayer_channel(bayer, i, j);
            // Nearest sites only: the centre alone where it has the channel,
            // else the 2 or 4 neighbours that do.
            bool own = mrt::render::bayer_channel(bayer, x, y) == c;
            if (own && (i != x || j != y)) continue;
            sum[c] += f.mosaic[static_cast<size_t>(j) * w_ + i];
            ++n[c];
          }
        float* px = &rgb_[(static_cast<size_t>(y) * w_ + x) * 3];
        for (int c = 0; c < 3; ++c) px[c] = static_cast<float>(sum[c] / n[c]);
      }
  }
  int width() const { return w_; }
  int height() const { return h_; }
  float at(int x, int y, int c) const { return rgb_[(static_cast<size_t>(y) * w_ + x) * 3 + c]; }

 private:
  int w_, h_;
  std::vector<float> rgb_;
};

// Mass, centroid and central second moments of a weight over pixels.
struct Moments {
  double mass = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;
  // Eigenvalues of the second moments, larger first, and the direction of
  // the smaller one's axis.
  double major() const { return 0.5 * (xx + yy) + std::hypot(0.5 * (xx - yy), xy); }
  double minor() const { return 0.5 * (xx + yy) - std::hypot(0.5 * (xx - yy), xy); }
  double minor_axis_angle() const { return 0.5 * std::atan2(2 * xy, xx - yy) + M_PI / 2; }
};

template <class Weight>
Moments moments_near(const Demosaic& d, double cx, double cy, double window, Weight weight) {
  Moments m;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const int x0 = std::max(0, static_cast<int>(cx - window)), x1 = std::min(d.width() - 1, static_cast<int>(cx + window) + 1);
  const int y0 = std::max(0, static_cast<int>(cy - window)), y1 = std::min(d.height() - 1, static_cast<int>(cy + window) + 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      if (std::hypot(x - cx, y - cy) > window) continue;
      double w = weight(x, y);
      m.mass += w;
      sx += w * x;
      sy += w * y;
      sxx += w * x * x;
      sxy += w * x * y;
      syy += w * y * y;
    }
  m.x = sx / m.mass;
  m.y = sy / m.mass;
  m.xx = sxx / m.mass - m.x * m.x;
  m.xy = sxy / m.mass - m.x * m.y;
  m.yy = syy / m.mass - m.y * m.y;
  return m;
}

// The redness (R - G) / 180 of a red ring: 1 on the ring, 0 on grey floor,
// white and black. It is linear in the image (no clamp), so on a clean frame
// (no noise, texture or lighting) blur and the demosaic move neither its
// centroid nor its mass, and add the same variance along every axis.
inline Moments ring_moments(const Demosaic& d, double cx, double cy, double window) {
  return moments_near(d, cx, cy, window, [&](int x, int y) { return (d.at(x, y, 0) - d.at(x, y, 1)) / 180.0; });
}

// Radius of a ring of MARKER.md (0.84 R .. R) with that much area: the
// geometric mean of the axes of an elliptic one.
inline double ring_radius(const Moments& ring) { return std::sqrt(ring.mass / (M_PI * (1 - 0.84 * 0.84))); }

// Semi-axes (a >= b) of the elliptic ring, from its area and the difference
// of its second moments, in which every isotropic spread (blur, demosaic)
// cancels. An annulus 0.84..1 of an ellipse a x b has moments a^2 k, b^2 k.
inline void ring_axes(const Moments& ring, double& a, double& b) {
  const double k = (1 + 0.84 * 0.84) / 4, diff = (ring.major() - ring.minor()) / k, prod = ring_radius(ring);
  a = std::sqrt(0.5 * (diff + std::sqrt(diff * diff + 4 * prod * prod * prod * prod)));
  b = prod * prod / a;
}

// Direction from the ring's centre to the centroid of what is dark in green
// within 0.74 of its radius: the pentagon of an id-0 marker (all cells
// white), which lies along the forward axis. The window is symmetric about
// that axis, so it cuts the pentagon evenly.
inline double pentagon_direction(const Demosaic& d, const Moments& ring, double radius) {
  Moments dark = moments_near(d, ring.x, ring.y, 0.74 * radius,
                              [&](int x, int y) { return std::clamp((235.0 - d.at(x, y, 1)) / 210.0, 0.0, 1.0); });
  return std::atan2(dark.y - ring.y, dark.x - ring.x);
}

inline double angle_diff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

}  // namespace mrt_test
