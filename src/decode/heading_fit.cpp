#include "decode/heading_fit.hpp"

#include <algorithm>
#include <cmath>

#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

double wrap_angle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

// (s - 1/2) is +-1/2 on clean black and white: a perfect match scores ~1.
double match_of(const TemplateSums& m) { return m.w > 0 ? 2.0 * m.match / m.w : 0; }

// Successive parabolic interpolation around `a`: a vertex step when `a` is
// a local maximum of the three samples, an uphill step otherwise; after a
// vertex step the spacing h is multiplied by `shrink`.
HeadingFit parabolic_peak(const DiscPixels& px, double radius, const MarkerInk& ink, const TemplateBlur& blur,
                          double a, double h, int rounds, double shrink) {
  double f0 = marker_match(px, radius, a, ink, blur);
  TemplateSums last;
  bool ended_at_vertex = false;  // the last step was an accepted vertex (no step after it)
  for (int r = 0, moves = 0; r < rounds && moves < 3 * rounds; ++moves) {
    const double fm = marker_match(px, radius, a - h, ink, blur), fp = marker_match(px, radius, a + h, ink, blur);
    if (fm > f0 || fp > f0) {
      a += fp > fm ? h : -h;
      f0 = std::max(fm, fp);
      ended_at_vertex = false;
      continue;
    }
    const double denom = fm - 2 * f0 + fp;
    bool vertex = false;
    if (denom < 0) {
      const double na = a + 0.5 * h * (fm - fp) / denom;
      // With the statistics: where the fit ends here, its correlation is
      // then known too.
      const TemplateSums at_vertex = template_sums(px, radius, na, ink, blur, true);
      const double fn = match_of(at_vertex);
      if (fn >= f0) {
        a = na;
        f0 = fn;
        last = at_vertex;
        vertex = true;
      }
    }
    ended_at_vertex = vertex;
    h *= shrink;
    ++r;
  }
  HeadingFit fit;
  fit.heading = wrap_angle(a);
  // (Sums at a heading the wrap moved were summed at another angle's cosine.)
  fit.has_sums = ended_at_vertex && fit.heading == a;
  if (fit.has_sums) fit.sums = last;
  fit.score = f0;
  fit.ok = std::isfinite(fit.heading) && std::isfinite(f0);
  return fit;
}

// The coarse search's headings, 2 pi k / kCoarse, with their cosines and
// sines (computed once, as template_sums would for each call).
constexpr int kCoarse = 24;
struct CoarseHeadings {
  double a[kCoarse], c[kCoarse], s[kCoarse];
  CoarseHeadings() {
    for (int k = 0; k < kCoarse; ++k) {
      a[k] = 2 * M_PI * k / kCoarse;
      c[k] = std::cos(a[k]);
      s[k] = std::sin(a[k]);
    }
  }
};
const CoarseHeadings kCoarseHeadings;

// fit_heading's subsample of the disc for the coarse search.
struct CoarsePixels {
  DiscPixels sub;
};

}  // namespace

double marker_match(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                    const TemplateBlur& blur) {
  return match_of(template_sums(px, radius, heading, ink, blur, false));
}

double marker_correlation(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                          const TemplateBlur& blur) {
  return correlation_of(template_sums(px, radius, heading, ink, blur, true));
}

double correlation_of(const TemplateSums& m) {
  if (!(m.w > 0)) return 0;
  const double cov = m.ts - m.t * m.s / m.w, vt = m.tt - m.t * m.t / m.w, vs = m.ss - m.s * m.s / m.w;
  return vt > 1e-9 && vs > 1e-9 ? cov / std::sqrt(vt * vs) : 0;
}

HeadingFit fit_heading(const DiscPixels& px, double radius, const TemplateBlur& blur) {
  HeadingFit fit;
  if (px.count < 16 || !(px.white - px.black > 0) || !(radius > 1)) return fit;
  // Coarse: every 15 degrees on every 4th to 8th pixel (at least ~40 of
  // them: every 8th from R ~ 13 px up). The pentagon covers about half the
  // disc, so the match peak is far wider than the step; 16 steps of 22.5
  // degrees found the same peaks, but left the final headings less precise
  // (small16 0.22 against 0.19 deg RMS).
  DiscPixels& sub = thread_buffers<CoarsePixels>().sub;
  subsample(px, std::clamp(static_cast<int>(px.count / 40), 4, 8), sub);
  double best = -1e9, best_a = 0;
  const CoarseHeadings& coarse = kCoarseHeadings;
  TemplateSums sums[kCoarse];
  template_sums(sub, radius, coarse.c, coarse.s, kCoarse, MarkerInk::pentagon_only(), blur, false, sums);
  for (int k = 0; k < kCoarse; ++k) {
    const double m = match_of(sums[k]);
    if (m > best) {
      best = m;
      best_a = coarse.a[k];
    }
  }
  // One wide parabolic step is enough here: refine_heading finishes the job.
  return parabolic_peak(px, radius, MarkerInk::pentagon_only(), blur, best_a, 2 * M_PI / kCoarse / 2, 1, 1.0);
}

HeadingFit refine_heading(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                          const TemplateBlur& blur) {
  if (px.count < 16 || !(px.white - px.black > 0) || !(radius > 1)) return HeadingFit{};
  // A wide, fixed spacing: when the model fits, the match is the image's
  // correlation with a rotated copy of itself, symmetric in the angle error
  // whatever its shape, so the point where f(a - h) = f(a + h) is the true
  // heading, and a wide h averages over the pixel-grid ripple that a narrow
  // parabola would chase.
  return parabolic_peak(px, radius, ink, blur, heading, 6.0 * M_PI / 180, 1, 1.0);
}

}  // namespace decode
}  // namespace mrt
