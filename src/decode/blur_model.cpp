#include "decode/blur_model.hpp"

#include <algorithm>
#include <cmath>

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

double gauss_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Half maximum of box(1) * Gauss(t) at r: Phi((r + 1/2) / t) - Phi((r - 1/2) / t).
double box_gauss(double r, double t) {
  if (t <= 1e-9) return std::abs(r) < 0.5 ? 1.0 : (std::abs(r) == 0.5 ? 0.5 : 0.0);
  return gauss_cdf((r + 0.5) / t) - gauss_cdf((r - 0.5) / t);
}

double fwhm_exact(double t) {
  if (t <= 1e-9) return 1.0;
  const double half = 0.5 * box_gauss(0, t);
  double lo = 0, hi = 0.5 + 6 * t;  // box_gauss(lo) > half > box_gauss(hi)
  for (int i = 0; i < 60; ++i) {
    const double m = 0.5 * (lo + hi);
    (box_gauss(m, t) > half ? lo : hi) = m;
  }
  return lo + hi;  // twice the half-maximum radius
}

// fwhm_exact on t = 0, 0.05, ..., 4: interpolated, since the decoder asks
// for it per ray.
struct FwhmTable {
  static constexpr int kSize = 81;
  static constexpr double kStep = 0.05;
  double fwhm[kSize];
  FwhmTable() {
    for (int i = 0; i < kSize; ++i) fwhm[i] = fwhm_exact(i * kStep);
  }
};
const FwhmTable kFwhm;

// The rays that measured the ring's width: cos 2t, sin 2t of the ray's
// angle t, the squared width, and the row's weight (1, or 0 for an outlier).
struct WidthRows {
  int n = 0;
  double c2[kRingRays], s2[kRingRays], width2[kRingRays], w[kRingRays];
};

// Least squares of y = A + B cos 2t + C sin 2t over the weighted rows.
bool fit_second_harmonic(const WidthRows& rows, double out[3]) {
  // The normal equations' sums of w (1, c2, s2)_p (1, c2, s2)_q and
  // w (1, c2, s2)_p y, each product taken in that order.
  double M[3][3] = {}, v[3] = {};
  for (int i = 0; i < rows.n; ++i) {
    const double w = rows.w[i], c = rows.c2[i], s = rows.s2[i], y = rows.width2[i];
    const double wc = w * c, ws = w * s;
    M[0][0] += w;
    M[0][1] += wc;
    M[0][2] += ws;
    M[1][0] += wc;
    M[1][1] += wc * c;
    M[1][2] += wc * s;
    M[2][0] += ws;
    M[2][1] += ws * c;
    M[2][2] += ws * s;
    v[0] += w * y;
    v[1] += wc * y;
    v[2] += ws * y;
  }
  // A weak pull of the harmonics to 0 keeps few, one-sided rays regular.
  M[1][1] += 1.0;
  M[2][2] += 1.0;
  // Cramer's rule on the 3 x 3 system.
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(M);
  if (!(std::abs(d) > 1e-12)) return false;
  for (int c = 0; c < 3; ++c) {
    double T[3][3];
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) T[p][q] = q == c ? v[p] : M[p][q];
    out[c] = det3(T) / d;
  }
  return true;
}

// The ringness image's own blur across the ring without any optical blur:
// its bilinear demosaic interpolates red over 2 px. Measured on rendered
// rings (tests/decode, blur 0).
constexpr double kDemosaicSigma = 0.75;

// A motion smear of L px widens the ring's half-peak band by less than L
// where L is not much larger than the ring: this scales the harmonic's
// amplitude back to L (measured on rendered markers, L = 2..10 px).
constexpr double kMotionFromWidth = 1.15;
constexpr double kAcrossPerMotion2 = 0.015;

}  // namespace

double box_gauss_fwhm(double t) {
  if (!(t > 0)) return 1.0;
  const double x = t / FwhmTable::kStep;
  const int i = static_cast<int>(x);
  if (i >= FwhmTable::kSize - 1) return fwhm_exact(t);
  const double f = x - i;
  return kFwhm.fwhm[i] * (1 - f) + kFwhm.fwhm[i + 1] * f;
}

double box_gauss_sigma_for_fwhm(double fwhm) {
  if (!(fwhm > 1.0)) return 0.0;
  // The table is increasing in t: bisect it.
  int lo = 0, hi = FwhmTable::kSize - 1;
  if (fwhm >= kFwhm.fwhm[hi]) return fwhm / 2.3548;  // wide blur: the box hardly matters
  while (hi - lo > 1) {
    const int m = (lo + hi) / 2;
    (kFwhm.fwhm[m] < fwhm ? lo : hi) = m;
  }
  const double f = (fwhm - kFwhm.fwhm[lo]) / (kFwhm.fwhm[hi] - kFwhm.fwhm[lo]);
  return (lo + f) * FwhmTable::kStep;
}

BlurEstimate estimate_blur(const RayScan& scan, const RingEllipses& ellipses, double radius) {
  BlurEstimate out;
  if (!ellipses.has[0] || !ellipses.has[1] || !(radius > 1)) return out;
  bool inner_in[kRingRays] = {}, outer_in[kRingRays] = {};
  for (const RingEdgePoint& p : scan.points) (p.kind == EdgeKind::Inner ? inner_in : outer_in)[p.ray] |= p.inlier;
  WidthRows rows;
  const double ring_width = (marker::kRingOuter - marker::kRingInner) * radius;
  double printed_sum = 0;
  for (int k = 0; k < kRingRays; ++k) {
    const RayCrossing& c = scan.crossing[k];
    if (!c.found || !(c.r_outer > 0) || !inner_in[k] || !outer_in[k]) continue;
    const double dx = ray_dx(k), dy = ray_dy(k);
    const double width = c.r_outer - c.r_inner;
    // The printed width along this ray scales with the ring's local radius.
    const double local = 0.5 * (ellipses.radius_at(0, dx, dy) + ellipses.radius_at(1, dx, dy));
    printed_sum += ring_width * local / (0.5 * (marker::kRingInner + marker::kRingOuter) * radius);
    rows.c2[rows.n] = dx * dx - dy * dy;
    rows.s2[rows.n] = 2 * dx * dy;
    rows.width2[rows.n] = width * width;
    rows.w[rows.n] = 1.0;
    ++rows.n;
  }
  out.rays = rows.n;
  if (out.rays < 6) return out;
  const double printed = printed_sum / out.rays;
  // The squared half-peak width across the ring, as a second harmonic of
  // the angle: motion over L px along angle a widens the ring by about
  // L |cos(t - a)| at angle t, which adds (L^2 / 2)(1 + cos 2(t - a)) to the
  // squared width where the motion dominates the ring's own width.
  double h[3];
  if (!fit_second_harmonic(rows, h)) return out;
  // One round against outliers (a ray through a glint or a cable's edge).
  double dev[kRingRays], sorted[kRingRays];
  for (int i = 0; i < rows.n; ++i)
    sorted[i] = dev[i] = std::abs(rows.width2[i] - (h[0] + h[1] * rows.c2[i] + h[2] * rows.s2[i]));
  std::nth_element(sorted, sorted + rows.n / 2, sorted + rows.n);
  const double cut = std::max(3.0 * 1.4826 * sorted[rows.n / 2], 0.05 * printed * printed);
  int outliers = 0;
  for (int i = 0; i < rows.n; ++i) {
    rows.w[i] = dev[i] <= cut ? 1.0 : 0.0;
    outliers += rows.w[i] == 0;
  }
  // With no outlier the fit would be the same one again.
  if (outliers > 0 && !fit_second_harmonic(rows, h)) return out;
  const double amp = std::hypot(h[1], h[2]);
  // Ray-to-ray scatter alone makes a harmonic too, the larger the blurrier
  // the ring: it is motion only when it stands out of that scatter (four
  // standard errors of the harmonic's amplitude) and is over 1.5 px.
  double ss = 0, used = 0;
  for (int i = 0; i < rows.n; ++i) {
    const double r = rows.width2[i] - (h[0] + h[1] * rows.c2[i] + h[2] * rows.s2[i]);
    ss += rows.w[i] * r * r;
    used += rows.w[i];
  }
  const double amp_error = used > 3 ? std::sqrt(ss / (used - 3)) * std::sqrt(2.0 / used) : 1e9;
  double motion = kMotionFromWidth * std::sqrt(2.0 * amp);
  double across = h[0] - amp;  // squared width across the motion: the blur alone
  if (motion < 1.5 || amp < 4 * amp_error) {
    motion = 0;
    across = h[0];
  }
  double ring_sigma = box_gauss_sigma_for_fwhm(std::sqrt(std::max(across, 0.0)) / printed) * printed;
  // The harmonic overestimates the width across the motion (the true shape
  // is flat there), by about this share of the motion squared (measured as
  // kMotionFromWidth).
  ring_sigma = std::sqrt(std::max(0.0, ring_sigma * ring_sigma - kAcrossPerMotion2 * motion * motion));
  out.ring_sigma = ring_sigma;
  out.sigma = std::sqrt(std::max(0.0, ring_sigma * ring_sigma - kDemosaicSigma * kDemosaicSigma));
  out.motion = motion;
  const double angle = 0.5 * std::atan2(h[2], h[1]);
  out.motion_dx = std::cos(angle);
  out.motion_dy = std::sin(angle);
  out.ok = true;
  return out;
}

}  // namespace decode
}  // namespace mrt
