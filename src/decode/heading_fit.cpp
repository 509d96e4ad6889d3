#include "decode/heading_fit.hpp"

#include <algorithm>
#include <cmath>

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

// Template edge half-width in px: about the optical blur, so the match
// varies smoothly with the angle and the optimum is sub-degree.
constexpr double kSoftEdge = 0.8;

struct Edges {
  double nx[marker::kPentagonVertices], ny[marker::kPentagonVertices];
  double offset[marker::kPentagonVertices];  // px
};

// Outward unit normals and offsets of the pentagon edges, in px.
Edges pentagon_edges(double radius) {
  Edges e{};
  for (int i = 0; i < marker::kPentagonVertices; ++i) {
    marker::pentagon_edge(i, e.nx[i], e.ny[i], e.offset[i]);
    e.offset[i] *= radius;
  }
  return e;
}

double wrap_angle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace

double pentagon_match(const DiscPixels& px, double radius, double heading, int pixel_step) {
  const double span = px.white - px.black;
  if (px.value.empty() || !(span > 0)) return 0;
  static thread_local double cached_radius = -1;
  static thread_local Edges edges;
  if (cached_radius != radius) {
    edges = pentagon_edges(radius);
    cached_radius = radius;
  }
  const double c = std::cos(heading), s = std::sin(heading);
  // Marker-frame normals rotated into the image: n_img = Rot(heading) n.
  float nx[marker::kPentagonVertices], ny[marker::kPentagonVertices], off[marker::kPentagonVertices];
  for (int i = 0; i < marker::kPentagonVertices; ++i) {
    nx[i] = static_cast<float>(c * edges.nx[i] - s * edges.ny[i]);
    ny[i] = static_cast<float>(s * edges.nx[i] + c * edges.ny[i]);
    off[i] = static_cast<float>(edges.offset[i]);
  }
  const float fc = static_cast<float>(c), fs = static_cast<float>(s);
  const float bx0 = static_cast<float>((marker::kBarcodeX0 - 0.04) * radius);
  const float bx1 = static_cast<float>((marker::kBarcodeX1 + 0.04) * radius);
  const float by = static_cast<float>((marker::kBarcodeHalfY + 0.04) * radius);
  const float inv_soft = static_cast<float>(1.0 / kSoftEdge);
  const float white = static_cast<float>(px.white), inv_span = static_cast<float>(1.0 / span);
  double sum = 0;
  int used = 0;
  const size_t n = px.value.size();
  for (size_t i = 0; i < n; i += pixel_step) {
    const float dx = px.dx[i], dy = px.dy[i];
    const float u = dx * fc + dy * fs, w = -dx * fs + dy * fc;
    // The barcode's content is unknown here: don't care.
    if (u > bx0 && u < bx1 && std::abs(w) < by) continue;
    float sd = -1e9f;
    for (int e = 0; e < marker::kPentagonVertices; ++e) sd = std::max(sd, nx[e] * dx + ny[e] * dy - off[e]);
    const float t = std::clamp(-sd * inv_soft, -1.0f, 1.0f);
    const float dark = (white - px.value[i]) * inv_span - 0.5f;
    sum += t * dark;
    ++used;
  }
  // dark - 0.5 is +-0.5 on clean black / white: scale to ~1 for a perfect match.
  return used ? 2.0 * sum / used : 0;
}

HeadingFit fit_heading(const DiscPixels& px, double radius) {
  HeadingFit fit;
  if (px.value.size() < 16 || !(px.white - px.black > 0) || !(radius > 1)) return fit;
  // Coarse: every 10 degrees on half the pixels; the pentagon spans ~60
  // degrees at its tip, so the true peak is never between samples unseen.
  constexpr int kCoarse = 36;
  double best = -1e9, best_a = 0;
  double coarse[kCoarse];
  for (int k = 0; k < kCoarse; ++k) {
    const double a = 2 * M_PI * k / kCoarse;
    coarse[k] = pentagon_match(px, radius, a, 2);
    if (coarse[k] > best) {
      best = coarse[k];
      best_a = a;
    }
  }
  // Fine: golden-section search on all pixels around the coarse peak.
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double lo = best_a - 2 * M_PI / kCoarse, hi = best_a + 2 * M_PI / kCoarse;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = pentagon_match(px, radius, x1), f2 = pentagon_match(px, radius, x2);
  while (hi - lo > 1e-4) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = pentagon_match(px, radius, x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = pentagon_match(px, radius, x1);
    }
  }
  fit.heading = wrap_angle(0.5 * (lo + hi));
  fit.score = std::max(f1, f2);
  fit.ok = std::isfinite(fit.heading);
  return fit;
}

}  // namespace decode
}  // namespace mrt
