#include "decode/ring_fit.hpp"

#include <algorithm>
#include <cmath>

#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

// One edge kind's points as columns relative to the rays' origin, for the
// sums below; `in` is 1 for inliers, 0 otherwise (outliers and nothing else
// stay in the columns, so the sums are those over the inliers exactly).
struct KindColumns {
  std::vector<double> x, y, in;
  std::vector<int> index;  // into the caller's points
  int inliers = 0;
};

// The algebraic (Kasa) circle x^2 + y^2 = 2 a x + 2 b y + c_k of one kind's
// inliers is built from these.
struct KasaSums {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, yy = 0, xz = 0, yz = 0;
};

MRT_SIMD_CLONES KasaSums kasa_sums(const double* __restrict xs, const double* __restrict ys,
                                   const double* __restrict in, int count) {
  double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
#pragma omp simd reduction(+ : n, sx, sy, sz, sxx, sxy, syy, sxz, syz)
  for (int i = 0; i < count; ++i) {
    const double w = in[i], x = xs[i], y = ys[i], z = x * x + y * y;
    n += w;
    sx += w * x;
    sy += w * y;
    sz += w * z;
    sxx += w * x * x;
    sxy += w * x * y;
    syy += w * y * y;
    sxz += w * x * z;
    syz += w * y * z;
  }
  return {n, sx, sy, sz, sxx, sxy, syy, sxz, syz};
}

// Parameters of the Gauss-Newton steps, in this order.
enum Param { kA, kB, kR0, kCos0, kSin0, kR1, kCos1, kSin1, kParams };

// One kind's Gauss-Newton sums over its inliers. For a point at distance
// rho and angle t from the centre (c, s = cos t, sin t; C, S = cos 2t,
// sin 2t), the residual is e = rho - (r + p C + q S) and its derivatives
// are ja, jb (centre) and -1, -C, -S (the kind's radius and harmonics):
// the normal equations need only these products.
struct StepSums {
  double aa = 0, ab = 0, bb = 0, ae = 0, be = 0;  // ja ja, ja jb, jb jb, ja e, jb e
  double n = 0, C = 0, S = 0, CC = 0, CS = 0, SS = 0;
  double a = 0, aC = 0, aS = 0, b = 0, bC = 0, bS = 0;  // ja, ja C, ..., jb S
  double e = 0, eC = 0, eS = 0;
  double ee = 0;  // squared residuals
};

MRT_SIMD_CLONES StepSums step_sums(const double* __restrict xs, const double* __restrict ys,
                                   const double* __restrict in, int count, double ca, double cb, double r,
                                   double p, double q) {
  double aa = 0, ab = 0, bb = 0, ae = 0, be = 0, n = 0, sC = 0, sS = 0, CC = 0, CS = 0, SS = 0;
  double sa = 0, aC = 0, aS = 0, sb = 0, bC = 0, bS = 0, se = 0, eC = 0, eS = 0, ee = 0;
#pragma omp simd reduction(+ : aa, ab, bb, ae, be, n, sC, sS, CC, CS, SS, sa, aC, aS, sb, bC, bS, se, eC, eS, ee)
  for (int i = 0; i < count; ++i) {
    const double dx = xs[i] - ca, dy = ys[i] - cb;
    const double rho = vmax(std::sqrt(dx * dx + dy * dy), 1e-9);
    const double w = rho > 1e-6 ? in[i] : 0.0;
    const double c = dx / rho, s = dy / rho;
    const double C = c * c - s * s, S = 2 * c * s;
    const double e = rho - (r + p * C + q * S);
    // Moving the centre turns the angle t, and with it the harmonics.
    const double g = 2 * (q * C - p * S) / rho;
    const double ja = -c - s * g, jb = -s + c * g;
    aa += w * ja * ja;
    ab += w * ja * jb;
    bb += w * jb * jb;
    ae += w * ja * e;
    be += w * jb * e;
    n += w;
    sC += w * C;
    sS += w * S;
    CC += w * C * C;
    CS += w * C * S;
    SS += w * S * S;
    sa += w * ja;
    aC += w * ja * C;
    aS += w * ja * S;
    sb += w * jb;
    bC += w * jb * C;
    bS += w * jb * S;
    se += w * e;
    eC += w * e * C;
    eS += w * e * S;
    ee += w * e * e;
  }
  return {aa, ab, bb, ae, be, n, sC, sS, CC, CS, SS, sa, aC, aS, sb, bC, bS, se, eC, eS, ee};
}

// |residual| of every point of one kind to its ellipse.
MRT_SIMD_CLONES void abs_residuals(const double* __restrict xs, const double* __restrict ys, int count,
                                   double ca, double cb, double r, double p, double q, double* __restrict out) {
  for (int i = 0; i < count; ++i) {
    const double dx = xs[i] - ca, dy = ys[i] - cb;
    const double rho = vmax(std::sqrt(dx * dx + dy * dy), 1e-9);
    const double c = dx / rho, s = dy / rho;
    out[i] = vabs(rho - (r + p * (c * c - s * s) + q * (2 * c * s)));
  }
}

// How many inliers' residuals lie below `lo` and below `hi`, of how many.
struct BelowCounts {
  double below_lo = 0, below_hi = 0, inliers = 0;
};

MRT_SIMD_CLONES BelowCounts count_below(const double* __restrict res, const double* __restrict in, int count,
                                        double lo, double hi) {
  double below_lo = 0, below_hi = 0, inliers = 0;
#pragma omp simd reduction(+ : below_lo, below_hi, inliers)
  for (int i = 0; i < count; ++i) {
    below_lo += res[i] < lo ? in[i] : 0.0;
    below_hi += res[i] < hi ? in[i] : 0.0;
    inliers += in[i];
  }
  return {below_lo, below_hi, inliers};
}

// The points within `thr` become the inliers (in = 1, else 0).
struct FlagUpdate {
  double inliers = 0, changed = 0;
};

MRT_SIMD_CLONES FlagUpdate flag_inliers(const double* __restrict res, int count, double thr, double* __restrict in) {
  double inliers = 0, changed = 0;
#pragma omp simd reduction(+ : inliers, changed)
  for (int i = 0; i < count; ++i) {
    const double now = res[i] < thr ? 1.0 : 0.0;
    changed += vabs(now - in[i]);
    inliers += now;
    in[i] = now;
  }
  return {inliers, changed};
}

// The inliers' squared residuals to one kind's ellipse, and their number.
struct ResidualSums {
  double ee = 0, n = 0;
};

MRT_SIMD_CLONES ResidualSums residual_sums(const double* __restrict xs, const double* __restrict ys,
                                           const double* __restrict in, int count, double ca, double cb, double r,
                                           double p, double q) {
  double ee = 0, n = 0;
#pragma omp simd reduction(+ : ee, n)
  for (int i = 0; i < count; ++i) {
    const double dx = xs[i] - ca, dy = ys[i] - cb;
    const double rho = vmax(std::sqrt(dx * dx + dy * dy), 1e-9);
    const double w = rho > 1e-6 ? in[i] : 0.0;
    const double c = dx / rho, s = dy / rho;
    const double e = rho - (r + p * (c * c - s * s) + q * (2 * c * s));
    ee += w * e * e;
    n += w;
  }
  return {ee, n};
}

// Solves the symmetric positive definite N x N system A x = b (row-major)
// by Cholesky; false when a pivot vanishes. N is a compile-time size and
// `GCC unroll` makes the loops straight-line code (as loops over a run-time
// n their counters and branches cost about as much as the arithmetic).
template <int N>
bool solve_spd(const double* A, const double* b, double* x) {
  double L[N * N] = {};
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i)
#pragma GCC unroll 16
    for (int j = 0; j <= i; ++j) {
      double sum = A[i * N + j];
#pragma GCC unroll 16
      for (int k = 0; k < j; ++k) sum -= L[i * N + k] * L[j * N + k];
      if (i == j) {
        if (!(sum > 1e-12)) return false;
        L[i * N + i] = std::sqrt(sum);
      } else {
        L[i * N + j] = sum / L[j * N + j];
      }
    }
  double y[N];
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
    double sum = b[i];
#pragma GCC unroll 16
    for (int k = 0; k < i; ++k) sum -= L[i * N + k] * y[k];
    y[i] = sum / L[i * N + i];
  }
#pragma GCC unroll 16
  for (int i = N - 1; i >= 0; --i) {
    double sum = y[i];
#pragma GCC unroll 16
    for (int k = i + 1; k < N; ++k) sum -= L[k * N + i] * x[k];
    x[i] = sum / L[i * N + i];
  }
  return true;
}

// The circle start: Kasa on both kinds, concentric.
RingEllipses kasa_start(const KindColumns cols[2]) {
  RingEllipses e;
  double A[4 * 4] = {}, rhs[4] = {};
  for (int k = 0; k < 2; ++k) {
    e.has[k] = cols[k].inliers >= 3;
    if (!e.has[k]) {
      A[(2 + k) * 4 + 2 + k] = 1;  // unused radius: keep the system regular
      continue;
    }
    const KasaSums s = kasa_sums(cols[k].x.data(), cols[k].y.data(), cols[k].in.data(),
                                 static_cast<int>(cols[k].x.size()));
    A[0] += 4 * s.xx;
    A[1] += 4 * s.xy;
    A[5] += 4 * s.yy;
    A[2 + k] = 2 * s.x;
    A[4 + 2 + k] = 2 * s.y;
    A[(2 + k) * 4 + 2 + k] = s.n;
    rhs[0] += 2 * s.xz;
    rhs[1] += 2 * s.yz;
    rhs[2 + k] = s.z;
  }
  if (!e.has[0] && !e.has[1]) return e;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j) A[i * 4 + j] = A[j * 4 + i];
  double sol[4];
  if (!solve_spd<4>(A, rhs, sol)) return e;
  e.cx = sol[0];
  e.cy = sol[1];
  for (int k = 0; k < 2; ++k) {
    const double r2 = sol[2 + k] + e.cx * e.cx + e.cy * e.cy;
    e.radius[k] = r2 > 0 ? std::sqrt(r2) : 0;
  }
  e.ok = std::isfinite(e.cx) && std::isfinite(e.cy);
  return e;
}

// Weak pull of the harmonics towards 0 (px^2 of residual per px^2 of
// harmonic): an arc-shaped part of a ring (frame border) does not pin them.
constexpr double kHarmonicPrior = 2.0;

// Gauss-Newton steps on the full model.
void gauss_newton(const KindColumns cols[2], RingEllipses& e, int steps) {
  for (int it = 0; it < steps; ++it) {
    double A[kParams * kParams] = {}, g[kParams] = {};
    for (int k = 0; k < 2; ++k) {
      const int r = k ? kR1 : kR0, pc = k ? kCos1 : kCos0, ps = k ? kSin1 : kSin0;
      if (!e.has[k]) {
        A[r * kParams + r] = A[pc * kParams + pc] = A[ps * kParams + ps] = 1;
        continue;
      }
      const StepSums s = step_sums(cols[k].x.data(), cols[k].y.data(), cols[k].in.data(),
                                   static_cast<int>(cols[k].x.size()), e.cx, e.cy, e.radius[k], e.cos2[k], e.sin2[k]);
      A[kA * kParams + kA] += s.aa;
      A[kA * kParams + kB] += s.ab;
      A[kB * kParams + kB] += s.bb;
      g[kA] -= s.ae;
      g[kB] -= s.be;
      // Derivatives by the kind's own parameters are -1, -C, -S.
      A[kA * kParams + r] = -s.a;
      A[kA * kParams + pc] = -s.aC;
      A[kA * kParams + ps] = -s.aS;
      A[kB * kParams + r] = -s.b;
      A[kB * kParams + pc] = -s.bC;
      A[kB * kParams + ps] = -s.bS;
      A[r * kParams + r] = s.n;
      A[r * kParams + pc] = s.C;
      A[r * kParams + ps] = s.S;
      A[pc * kParams + pc] = s.CC + kHarmonicPrior;
      A[pc * kParams + ps] = s.CS;
      A[ps * kParams + ps] = s.SS + kHarmonicPrior;
      g[r] = s.e;
      g[pc] = s.eC - kHarmonicPrior * e.cos2[k];
      g[ps] = s.eS - kHarmonicPrior * e.sin2[k];
    }
    for (int i = 0; i < kParams; ++i)
      for (int j = 0; j < i; ++j) A[i * kParams + j] = A[j * kParams + i];
    double delta[kParams];
    if (!solve_spd<kParams>(A, g, delta)) break;
    e.cx += delta[kA];
    e.cy += delta[kB];
    e.radius[0] += delta[kR0];
    e.cos2[0] += delta[kCos0];
    e.sin2[0] += delta[kSin0];
    e.radius[1] += delta[kR1];
    e.cos2[1] += delta[kCos1];
    e.sin2[1] += delta[kSin1];
    if (std::abs(delta[kA]) + std::abs(delta[kB]) < 1e-4) break;
  }
  e.ok = std::isfinite(e.cx) && std::isfinite(e.cy) && std::isfinite(e.radius[0]) && std::isfinite(e.radius[1]);
}

// select_inliers' residuals of each kind, and the inliers' ones.
struct InlierBuffers {
  std::vector<double> res[2], used;
};

// fit_ring_edges' points by kind.
struct EdgeColumns {
  KindColumns kind[2];
};

// Re-selects the inliers of both kinds against `e`: within 3 robust sigmas
// of the inliers' residuals, clamped so that sub-pixel noise does not thin
// them (floor) and a neighbour's ring (>= 0.16 R away) stays out (cap).
// Returns whether any flag changed.
bool select_inliers(KindColumns cols[2], const RingEllipses& e, double radius_hint) {
  InlierBuffers& buffers = thread_buffers<InlierBuffers>();
  std::vector<double> (&res)[2] = buffers.res;
  std::vector<double>& used = buffers.used;
  constexpr double kSigmas = 3.0 * 1.4826;  // robust sigmas of the threshold, from the median |residual|
  const double floor_thr = 0.35, cap_thr = std::max(floor_thr, 0.12 * radius_hint);
  // The median residual matters only between these (the threshold is
  // clamped beyond): counting the residuals below them settles most calls
  // without selecting the median.
  const double lo = floor_thr / kSigmas, hi = cap_thr / kSigmas;
  BelowCounts below;
  for (int k = 0; k < 2; ++k) {
    const int n = static_cast<int>(cols[k].x.size());
    res[k].resize(n);
    if (!e.has[k]) {
      std::fill(res[k].begin(), res[k].end(), 1e9);
    } else {
      abs_residuals(cols[k].x.data(), cols[k].y.data(), n, e.cx, e.cy, e.radius[k], e.cos2[k], e.sin2[k],
                    res[k].data());
    }
    const BelowCounts c = count_below(res[k].data(), cols[k].in.data(), n, lo, hi);
    below.below_lo += c.below_lo;
    below.below_hi += c.below_hi;
    below.inliers += c.inliers;
  }
  // The median is the (inliers / 2)-th smallest inlier residual.
  const double middle = std::floor(below.inliers / 2);
  double med = 0;
  if (below.inliers == 0) {
    med = 0;
  } else if (below.below_lo > middle) {
    med = 0.5 * lo;  // any median below lo: the threshold's floor
  } else if (below.below_hi <= middle) {
    med = 2.0 * hi;  // any median above hi: its cap
  } else {
    used.clear();
    for (int k = 0; k < 2; ++k)
      for (size_t i = 0; i < cols[k].x.size(); ++i)
        if (cols[k].in[i] > 0) used.push_back(res[k][i]);
    const size_t m = used.size() / 2;
    std::nth_element(used.begin(), used.begin() + static_cast<std::ptrdiff_t>(m), used.end());
    med = used[m];
  }
  const double thr = std::clamp(kSigmas * med, floor_thr, cap_thr);
  bool changed = false;
  for (int k = 0; k < 2; ++k) {
    const FlagUpdate u = flag_inliers(res[k].data(), static_cast<int>(cols[k].x.size()), thr, cols[k].in.data());
    cols[k].inliers = static_cast<int>(u.inliers);
    changed |= u.changed > 0;
  }
  return changed;
}

}  // namespace

EdgeFitResult fit_ring_edges(std::vector<RingEdgePoint>& points, double radius_hint, double ox, double oy,
                             int max_rounds) {
  KindColumns (&cols)[2] = thread_buffers<EdgeColumns>().kind;
  int filled[2] = {0, 0};
  for (KindColumns& c : cols) {
    c.x.resize(points.size());
    c.y.resize(points.size());
    c.in.resize(points.size());
    c.index.resize(points.size());
    c.inliers = 0;
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const int k = points[i].kind == EdgeKind::Outer ? 1 : 0;
    KindColumns& c = cols[k];
    const int at = filled[k]++;
    c.x[at] = points[i].x - ox;
    c.y[at] = points[i].y - oy;
    c.in[at] = points[i].inlier ? 1.0 : 0.0;
    c.index[at] = static_cast<int>(i);
    c.inliers += points[i].inlier;
  }
  for (int k = 0; k < 2; ++k) {
    cols[k].x.resize(filled[k]);
    cols[k].y.resize(filled[k]);
    cols[k].in.resize(filled[k]);
    cols[k].index.resize(filled[k]);
  }
  EdgeFitResult out;
  if (cols[0].inliers + cols[1].inliers < 6) return out;
  // Algebraic circles while the inliers settle, then geometric steps on
  // the full model, and one more selection against it: points far out on
  // an ellipse's long axis, which a circle had dropped, come back.
  RingEllipses e = kasa_start(cols);
  for (int round = 0; e.ok && round < max_rounds && select_inliers(cols, e, radius_hint); ++round)
    e = kasa_start(cols);  // the inliers changed: fit them
  if (!e.ok) return out;
  gauss_newton(cols, e, 1);
  if (!e.ok) return out;
  if (select_inliers(cols, e, radius_hint)) {
    for (int k = 0; k < 2; ++k) e.has[k] = cols[k].inliers >= 3;
    gauss_newton(cols, e, 1);
    if (!e.ok) return out;
  }
  // Inlier residuals of the final model.
  double ss = 0;
  int n = 0;
  for (int k = 0; k < 2; ++k) {
    if (!e.has[k]) continue;
    const ResidualSums s = residual_sums(cols[k].x.data(), cols[k].y.data(), cols[k].in.data(),
                                         static_cast<int>(cols[k].x.size()), e.cx, e.cy, e.radius[k], e.cos2[k],
                                         e.sin2[k]);
    ss += s.ee;
    n += static_cast<int>(s.n + 0.5);
    out.inliers[k] = static_cast<int>(s.n + 0.5);
  }
  out.residual_rms = n ? std::sqrt(ss / n) : 0;
  for (int k = 0; k < 2; ++k)
    for (size_t i = 0; i < cols[k].x.size(); ++i) points[cols[k].index[i]].inlier = cols[k].in[i] > 0;
  e.cx += ox;
  e.cy += oy;
  out.ellipses = e;
  return out;
}

}  // namespace decode
}  // namespace mrt
