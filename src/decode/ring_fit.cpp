#include "decode/ring_fit.hpp"
#include "decode/cpu_features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#endif

namespace mrt {
namespace decode {

namespace {

constexpr int kRays = 64;

struct EdgePoint {
  double x, y;  // relative to the fit origin
  int kind;     // 0 inner (rising) edge, 1 outer (falling) edge
  int ray;
  bool inlier;
};

struct Circle {
  double a = 0, b = 0;     // centre relative to the fit origin
  double r[2] = {0, 0};    // inner, outer radius
  bool has[2] = {false, false};
  bool ok = false;
};

struct RayTable {
  double dx[kRays], dy[kRays];
  RayTable() {
    for (int k = 0; k < kRays; ++k) {
      dx[k] = std::cos(2 * CV_PI * k / kRays);
      dy[k] = std::sin(2 * CV_PI * k / kRays);
    }
  }
};
const RayTable kRayDir;

inline float bilinear(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0) + x0;
  const float* r1 = img.ptr<float>(y0 + 1) + x0;
  return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
}

double median_of(std::vector<double>& v) {
  if (v.empty()) return 0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  return v[m];
}

// The median v[n / 2] of v[0, n) (reordering v), except that any value
// below lo stands for a median below lo, and above hi for one above hi: the
// caller clamps it to [lo, hi] anyway. Two counting passes settle most
// calls without the selection, whose comparisons the branch predictor
// mostly gets wrong.
double median_or_clamped(double* v, size_t n, double lo, double hi) {
  size_t below_lo = 0, below_hi = 0;
  for (size_t i = 0; i < n; ++i) {
    below_lo += v[i] < lo;
    below_hi += v[i] < hi;
  }
  const size_t m = n / 2;
  if (below_lo > m) return lo * 0.5;  // v[m] < lo
  if (below_hi <= m) return hi * 2.0;  // v[m] >= hi
  std::nth_element(v, v + m, v + n);
  return v[m];
}

// Solves the 4x4 system A x = b by Gaussian elimination with partial
// pivoting; false when a pivot vanishes (as cv::solve's LU would).
bool solve4(double A[4][4], double b[4], double x[4]) {
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(A[r][c]) > std::abs(A[p][c])) p = r;
    if (!(std::abs(A[p][c]) > 1e-13)) return false;
    if (p != c) {
      for (int k = 0; k < 4; ++k) std::swap(A[p][k], A[c][k]);
      std::swap(b[p], b[c]);
    }
    const double inv = 1.0 / A[c][c];
    for (int r = c + 1; r < 4; ++r) {
      const double f = A[r][c] * inv;
      if (f == 0) continue;
      for (int k = c + 1; k < 4; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = 3; r >= 0; --r) {
    double v = b[r];
    for (int k = r + 1; k < 4; ++k) v -= A[r][k] * x[k];
    x[r] = v / A[r][r];
  }
  return true;
}

double residual_of(const EdgePoint& p, const Circle& c) {
  return std::sqrt((p.x - c.a) * (p.x - c.a) + (p.y - c.b) * (p.y - c.b)) - c.r[p.kind];
}

struct Pass {
  std::vector<EdgePoint> pts;
  double origin_x = 0, origin_y = 0;  // where the rays start
  Circle circle;
  double level = 0;
  int visible = 0;
};

// Rays (every `ray_step`-th of kRays) from (ox, oy) between radii rmin and
// rmax, sampled every `step` px: on each, the first run of
// ringness above half the ring level is this ring (the origin lies inside
// the white disc, so a neighbour's ring or a distractor can only come after
// it); its rising and falling half-level crossings are the edge points.
// One ray's profile in the sample-major table.
struct Strided {
  const float* base;
  int stride;
  float operator[](int j) const { return base[static_cast<size_t>(j) * stride]; }
};

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define MRT_RING_AVX2 1
// The profiles of cast_rays eight rays at a time (AVX2 gathers): fills
// prof[j * (kRays / ray_step) + k / ray_step] (sample-major, so eight rays'
// samples are one store) up to len[k], the first sample that leaves the
// bilinear-safe box, and the maximum of every complete profile.
__attribute__((target("avx2,fma"))) void sample_rays_avx2(
    const float* base, size_t stride, double xlo, double ylo, double xhi, double yhi, double ox,
    double oy, double rmin, double step, int samples, int ray_step, float* prof, int* len, float* mxs) {
  const __m256 vxlo = _mm256_set1_ps(static_cast<float>(xlo)), vylo = _mm256_set1_ps(static_cast<float>(ylo));
  const __m256 vxhi = _mm256_set1_ps(static_cast<float>(xhi)), vyhi = _mm256_set1_ps(static_cast<float>(yhi));
  const __m256i vstride = _mm256_set1_epi32(static_cast<int>(stride));
  for (int k0 = 0; k0 < kRays; k0 += 8 * ray_step) {
    alignas(32) float x0[8], y0[8], sx[8], sy[8];
    for (int l = 0; l < 8; ++l) {
      const int k = k0 + l * ray_step;
      x0[l] = static_cast<float>(ox + rmin * kRayDir.dx[k]);
      y0[l] = static_cast<float>(oy + rmin * kRayDir.dy[k]);
      sx[l] = static_cast<float>(step * kRayDir.dx[k]);
      sy[l] = static_cast<float>(step * kRayDir.dy[k]);
    }
    const __m256 vx0 = _mm256_load_ps(x0), vy0 = _mm256_load_ps(y0);
    const __m256 vsx = _mm256_load_ps(sx), vsy = _mm256_load_ps(sy);
    __m256 alive = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
    __m256i vlen = _mm256_setzero_si256();
    __m256 vmx = _mm256_set1_ps(-1e9f);
    alignas(32) float out[8];
    for (int j = 0; j < samples; ++j) {
      const __m256 fj = _mm256_set1_ps(static_cast<float>(j));
      const __m256 x = _mm256_fmadd_ps(fj, vsx, vx0), y = _mm256_fmadd_ps(fj, vsy, vy0);
      const __m256 inb = _mm256_and_ps(
          _mm256_and_ps(_mm256_cmp_ps(x, vxlo, _CMP_GE_OQ), _mm256_cmp_ps(y, vylo, _CMP_GE_OQ)),
          _mm256_and_ps(_mm256_cmp_ps(x, vxhi, _CMP_LT_OQ), _mm256_cmp_ps(y, vyhi, _CMP_LT_OQ)));
      alive = _mm256_and_ps(alive, inb);
      if (_mm256_testz_ps(alive, alive)) break;
      const __m256i am = _mm256_castps_si256(alive);
      vlen = _mm256_sub_epi32(vlen, am);
      const __m256i ix = _mm256_cvttps_epi32(x), iy = _mm256_cvttps_epi32(y);
      const __m256 fx = _mm256_sub_ps(x, _mm256_cvtepi32_ps(ix)), fy = _mm256_sub_ps(y, _mm256_cvtepi32_ps(iy));
      const __m256i idx = _mm256_and_si256(_mm256_add_epi32(_mm256_mullo_epi32(iy, vstride), ix), am);
      const __m256 g00 = _mm256_i32gather_ps(base, idx, 4), g01 = _mm256_i32gather_ps(base + 1, idx, 4);
      const __m256 g10 = _mm256_i32gather_ps(base + stride, idx, 4);
      const __m256 g11 = _mm256_i32gather_ps(base + stride + 1, idx, 4);
      const __m256 top = _mm256_fmadd_ps(_mm256_sub_ps(g01, g00), fx, g00);
      const __m256 bot = _mm256_fmadd_ps(_mm256_sub_ps(g11, g10), fx, g10);
      const __m256 v = _mm256_fmadd_ps(_mm256_sub_ps(bot, top), fy, top);
      vmx = _mm256_blendv_ps(vmx, _mm256_max_ps(vmx, v), alive);
      _mm256_storeu_ps(prof + static_cast<size_t>(j) * (kRays / ray_step) + k0 / ray_step, v);
    }
    alignas(32) int lens[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(lens), vlen);
    _mm256_store_ps(out, vmx);
    for (int l = 0; l < 8; ++l) {
      len[k0 + l * ray_step] = lens[l];
      mxs[k0 + l * ray_step] = out[l];
    }
  }
}
#endif

Pass cast_rays(const cv::Mat& img, const cv::Rect& valid, double radius, double ox, double oy,
               double rmin, double rmax, int ray_step, double step) {
  Pass pass;
  pass.origin_x = ox;
  pass.origin_y = oy;
  pass.pts.reserve(2 * kRays / ray_step);
  const int samples = std::max(4, static_cast<int>((rmax - rmin) / step) + 1);
  static thread_local std::vector<float> prof;
  // Sample-major: prof[j * nr + k / ray_step] is sample j of ray k.
  const int nr = kRays / ray_step;
  prof.resize(static_cast<size_t>(nr) * samples + 8);
  std::array<int, kRays> len{};
  static thread_local std::vector<double> maxima;
  maxima.clear();
  // Bilinear sampling reads (x+1, y+1): keep one pixel inside `valid`.
  const double xlo = valid.x, ylo = valid.y;
  const double xhi = valid.x + valid.width - 1.001, yhi = valid.y + valid.height - 1.001;
  const float* base = img.ptr<float>(0);
  const size_t stride = img.step1();
#ifdef MRT_RING_AVX2
  if (cpu_has_avx2() && (kRays / ray_step) % 8 == 0 && stride < (1u << 20)) {
    std::array<float, kRays> mxs{};
    sample_rays_avx2(base, stride, xlo, ylo, xhi, yhi, ox, oy, rmin, step, samples, ray_step,
                     prof.data(), len.data(), mxs.data());
    for (int k = 0; k < kRays; k += ray_step)
      if (len[k] == samples) maxima.push_back(mxs[k]);
  } else
#endif
  {
  for (int k = 0; k < kRays; k += ray_step) {
    const double dx = kRayDir.dx[k], dy = kRayDir.dy[k];
    float* p = &prof[static_cast<size_t>(k / ray_step)];
    float mx = -1e9f;
    int j = 0;
    // Positions advance by a constant step along the ray.
    double x = ox + rmin * dx, y = oy + rmin * dy;
    const double sx = step * dx, sy = step * dy;
    // The samples lie on a segment: when both its ends are inside the
    // (convex) rectangle, so is every sample and the check can go.
    const double xe = x + (samples - 1) * sx, ye = y + (samples - 1) * sy;
    const bool all_in = x >= xlo + 1e-6 && y >= ylo + 1e-6 && x < xhi - 1e-6 && y < yhi - 1e-6 &&
                        xe >= xlo + 1e-6 && ye >= ylo + 1e-6 &&
                        xe < xhi - 1e-6 && ye < yhi - 1e-6;
    for (; j < samples; ++j, x += sx, y += sy) {
      if (!all_in && !(x >= xlo && y >= ylo && x < xhi && y < yhi)) break;
      const int ix = static_cast<int>(x), iy = static_cast<int>(y);
      const float fx = static_cast<float>(x - ix), fy = static_cast<float>(y - iy);
      const float* r0 = base + static_cast<size_t>(iy) * stride + ix;
      const float* r1 = r0 + stride;
      const float top = r0[0] + (r0[1] - r0[0]) * fx, bot = r1[0] + (r1[1] - r1[0]) * fx;
      const float v = top + (bot - top) * fy;
      p[static_cast<size_t>(j) * nr] = v;
      mx = std::max(mx, v);
    }
    len[k] = j;
    if (j == samples) maxima.push_back(mx);
  }
  }
  if (maxima.size() < static_cast<size_t>(kRays / 4 / ray_step)) {
    for (int k = 0; k < kRays; k += ray_step)
      if (len[k] > 0) {
        float mx = -1e9f;
        for (int j = 0; j < len[k]; ++j) mx = std::max(mx, prof[static_cast<size_t>(j) * nr + k / ray_step]);
        maxima.push_back(mx);
      }
  }
  pass.level = median_of(maxima);
  if (!(pass.level > 0)) return pass;
  const float half = static_cast<float>(0.5 * pass.level);
  const double max_width = 0.42 * radius;

  for (int k = 0; k < kRays; k += ray_step) {
    const Strided p{&prof[static_cast<size_t>(k / ray_step)], nr};
    const int n = len[k];
    if (n == samples) ++pass.visible;
    if (n < 2 || p[0] >= half) continue;
    int j = 1;
    while (j < n && p[j] < half) ++j;
    if (j >= n) continue;
    if (n < samples) ++pass.visible;  // cut by the frame border, but after the ring began
    const double dx = kRayDir.dx[k], dy = kRayDir.dy[k];
    const double r_in = rmin + (j - 1 + (half - p[j - 1]) / (p[j] - p[j - 1])) * step;
    pass.pts.push_back({ox + r_in * dx, oy + r_in * dy, 0, k, true});
    int m = j + 1;
    while (m < n && p[m] >= half) ++m;
    if (m >= n) continue;
    const double r_out = rmin + (m - 1 + (p[m - 1] - half) / (p[m - 1] - p[m])) * step;
    // A touching neighbour's ring or a distractor fused to this ring
    // makes the run too wide: its outer edge is not ours.
    if (r_out - r_in <= max_width) pass.pts.push_back({ox + r_out * dx, oy + r_out * dy, 1, k, true});
  }
  return pass;
}

// The edge points as columns (x, y relative to the fit origin; k1 = 1 for
// outer-edge points; in = 1 for inliers), padded to a multiple of 4 with
// in = 0, for the sums of the fits. Weights are products of 0/1 factors,
// so the sums are those over the selected points exactly (up to order).
struct PointColumns {
  std::vector<double> x, y, k1, in;
  size_t n = 0;  // padded size
  int count[2] = {0, 0};  // inliers of each kind
};

// |distance to the circle of the point's kind|, 0 for kinds without one.
void abs_residuals_scalar(const PointColumns& P, const Circle& c, double* out) {
  for (size_t i = 0; i < P.n; ++i) {
    const int kind = P.k1[i] > 0 ? 1 : 0;
    const double dx = P.x[i] - c.a, dy = P.y[i] - c.b;
    out[i] = c.has[kind] ? std::abs(std::sqrt(dx * dx + dy * dy) - c.r[kind]) : 0;
  }
}

#ifdef MRT_RING_AVX2
__attribute__((target("avx2,fma"))) void abs_residuals_avx2(const PointColumns& P, const Circle& c, double* out) {
  const __m256d va = _mm256_set1_pd(c.a), vb = _mm256_set1_pd(c.b);
  const __m256d vr0 = _mm256_set1_pd(c.r[0]), vdr = _mm256_set1_pd(c.r[1] - c.r[0]);
  const __m256d vh0 = _mm256_set1_pd(c.has[0] ? 1.0 : 0.0), vdh = _mm256_set1_pd((c.has[1] ? 1.0 : 0.0) - (c.has[0] ? 1.0 : 0.0));
  const __m256d absmask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  for (size_t i = 0; i < P.n; i += 4) {
    const __m256d k1 = _mm256_loadu_pd(&P.k1[i]);
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(&P.x[i]), va);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(&P.y[i]), vb);
    const __m256d d = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
    const __m256d res = _mm256_and_pd(_mm256_sub_pd(d, _mm256_add_pd(vr0, _mm256_mul_pd(k1, vdr))), absmask);
    const __m256d has = _mm256_add_pd(vh0, _mm256_mul_pd(k1, vdh));
    _mm256_storeu_pd(out + i, _mm256_mul_pd(res, has));
  }
}
#endif

// Both fits' 13 sums have one shape: w x x, w x y, w y y, w x z, w y z,
// then per kind (weights w0, w1) x, y, z and the count.
inline void add_sums_scalar(double out[13], double w, double w0, double w1, double x, double y, double z) {
  out[0] += w * x * x;
  out[1] += w * x * y;
  out[2] += w * y * y;
  out[3] += w * x * z;
  out[4] += w * y * z;
  out[5] += w0 * x;
  out[6] += w1 * x;
  out[7] += w0 * y;
  out[8] += w1 * y;
  out[9] += w0 * z;
  out[10] += w1 * z;
  out[11] += w0;
  out[12] += w1;
}

// Kasa sums: sxx sxy syy sxz syz, sx0 sx1, sy0 sy1, sz0 sz1, cnt0 cnt1.
void kasa_sums_scalar(const PointColumns& P, double h0, double h1, double out[13]) {
  for (int k = 0; k < 13; ++k) out[k] = 0;
  for (size_t i = 0; i < P.n; ++i) {
    const double w1 = P.in[i] * P.k1[i] * h1, w0 = P.in[i] * (1 - P.k1[i]) * h0, w = w0 + w1;
    const double x = P.x[i], y = P.y[i], z = x * x + y * y;
    add_sums_scalar(out, w, w0, w1, x, y, z);
  }
}

// Gauss-Newton sums: jxx jxy jyy gx gy, jx0 jx1, jy0 jy1, gr0 gr1, cnt0 cnt1.
void gn_sums_scalar(const PointColumns& P, double h0, double h1, double a, double b, double r0,
                    double r1, double out[13]) {
  for (int k = 0; k < 13; ++k) out[k] = 0;
  for (size_t i = 0; i < P.n; ++i) {
    const double dx = P.x[i] - a, dy = P.y[i] - b;
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d < 1e-9) continue;
    const double w1 = P.in[i] * P.k1[i] * h1, w0 = P.in[i] * (1 - P.k1[i]) * h0, w = w0 + w1;
    const double res = d - (P.k1[i] > 0 ? r1 : r0);
    const double ux = dx / d, uy = dy / d;
    add_sums_scalar(out, w, w0, w1, ux, uy, -res);
  }
}

#ifdef MRT_RING_AVX2
// The 13 lane-wise sums of the fits, each added up across its four lanes in
// a fixed order so the result does not depend on the compiler's choice.
__attribute__((target("avx2,fma"))) void reduce_sums(const __m256d acc[13], double out[13]) {
  alignas(32) double t[4];
  for (int k = 0; k < 13; ++k) {
    _mm256_store_pd(t, acc[k]);
    out[k] = (t[0] + t[1]) + (t[2] + t[3]);
  }
}

// add_sums_scalar four points at a time.
__attribute__((target("avx2,fma"))) inline void add_sums(__m256d acc[13], __m256d w, __m256d w0, __m256d w1,
                                                         __m256d x, __m256d y, __m256d z) {
  const __m256d wx = _mm256_mul_pd(w, x), wy = _mm256_mul_pd(w, y);
  acc[0] = _mm256_add_pd(acc[0], _mm256_mul_pd(wx, x));
  acc[1] = _mm256_add_pd(acc[1], _mm256_mul_pd(wx, y));
  acc[2] = _mm256_add_pd(acc[2], _mm256_mul_pd(wy, y));
  acc[3] = _mm256_add_pd(acc[3], _mm256_mul_pd(wx, z));
  acc[4] = _mm256_add_pd(acc[4], _mm256_mul_pd(wy, z));
  acc[5] = _mm256_add_pd(acc[5], _mm256_mul_pd(w0, x));
  acc[6] = _mm256_add_pd(acc[6], _mm256_mul_pd(w1, x));
  acc[7] = _mm256_add_pd(acc[7], _mm256_mul_pd(w0, y));
  acc[8] = _mm256_add_pd(acc[8], _mm256_mul_pd(w1, y));
  acc[9] = _mm256_add_pd(acc[9], _mm256_mul_pd(w0, z));
  acc[10] = _mm256_add_pd(acc[10], _mm256_mul_pd(w1, z));
  acc[11] = _mm256_add_pd(acc[11], w0);
  acc[12] = _mm256_add_pd(acc[12], w1);
}

__attribute__((target("avx2,fma"))) void kasa_sums_avx2(const PointColumns& P, double h0, double h1,
                                                        double out[13]) {
  __m256d acc[13];
  for (int k = 0; k < 13; ++k) acc[k] = _mm256_setzero_pd();
  const __m256d vh0 = _mm256_set1_pd(h0), vh1 = _mm256_set1_pd(h1), one = _mm256_set1_pd(1.0);
  for (size_t i = 0; i < P.n; i += 4) {
    const __m256d in = _mm256_loadu_pd(&P.in[i]), k1 = _mm256_loadu_pd(&P.k1[i]);
    const __m256d w1 = _mm256_mul_pd(_mm256_mul_pd(in, k1), vh1);
    const __m256d w0 = _mm256_mul_pd(_mm256_mul_pd(in, _mm256_sub_pd(one, k1)), vh0);
    const __m256d w = _mm256_add_pd(w0, w1);
    const __m256d x = _mm256_loadu_pd(&P.x[i]), y = _mm256_loadu_pd(&P.y[i]);
    const __m256d z = _mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y));
    add_sums(acc, w, w0, w1, x, y, z);
  }
  reduce_sums(acc, out);
}

__attribute__((target("avx2,fma"))) void gn_sums_avx2(const PointColumns& P, double h0, double h1, double a,
                                                      double b, double r0, double r1, double out[13]) {
  __m256d acc[13];
  for (int k = 0; k < 13; ++k) acc[k] = _mm256_setzero_pd();
  const __m256d vh0 = _mm256_set1_pd(h0), vh1 = _mm256_set1_pd(h1), one = _mm256_set1_pd(1.0);
  const __m256d va = _mm256_set1_pd(a), vb = _mm256_set1_pd(b), vr0 = _mm256_set1_pd(r0);
  const __m256d vdr = _mm256_set1_pd(r1 - r0), tiny = _mm256_set1_pd(1e-9);
  for (size_t i = 0; i < P.n; i += 4) {
    const __m256d in = _mm256_loadu_pd(&P.in[i]), k1 = _mm256_loadu_pd(&P.k1[i]);
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(&P.x[i]), va);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(&P.y[i]), vb);
    const __m256d d = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
    const __m256d ok = _mm256_cmp_pd(d, tiny, _CMP_GE_OQ);
    const __m256d inok = _mm256_and_pd(in, ok);
    const __m256d w1 = _mm256_mul_pd(_mm256_mul_pd(inok, k1), vh1);
    const __m256d w0 = _mm256_mul_pd(_mm256_mul_pd(inok, _mm256_sub_pd(one, k1)), vh0);
    const __m256d w = _mm256_add_pd(w0, w1);
    const __m256d ds = _mm256_max_pd(d, tiny);
    const __m256d res = _mm256_sub_pd(d, _mm256_add_pd(vr0, _mm256_mul_pd(k1, vdr)));
    const __m256d ux = _mm256_div_pd(dx, ds), uy = _mm256_div_pd(dy, ds);
    // -res: a - m * res and a + m * (-res) are the same in IEEE arithmetic.
    add_sums(acc, w, w0, w1, ux, uy, _mm256_sub_pd(_mm256_setzero_pd(), res));
  }
  reduce_sums(acc, out);
}
#endif

void kasa_sums(const PointColumns& P, double h0, double h1, double out[13]) {
#ifdef MRT_RING_AVX2
  if (cpu_has_avx2()) return kasa_sums_avx2(P, h0, h1, out);
#endif
  kasa_sums_scalar(P, h0, h1, out);
}

void gn_sums(const PointColumns& P, double h0, double h1, double a, double b, double r0, double r1,
             double out[13]) {
#ifdef MRT_RING_AVX2
  if (cpu_has_avx2()) return gn_sums_avx2(P, h0, h1, a, b, r0, r1, out);
#endif
  gn_sums_scalar(P, h0, h1, a, b, r0, r1, out);
}

// Concentric circles through the inlier points: an algebraic (Kasa) fit
// x^2 + y^2 = 2ax + 2by + c_k gives the start, a few Gauss-Newton steps on
// the geometric distances remove the Kasa bias on partly visible rings.
// The normal equations are built from per-kind sums (the design rows are
// (2x, 2y, [k = 0], [k = 1]), so a handful of sums give every entry).
Circle fit_concentric_columns(const PointColumns& P, int gauss_newton_steps) {
  Circle c;
  const int n0 = P.count[0], n1 = P.count[1];
  if (n0 + n1 < 6) return c;
  c.has[0] = n0 >= 3;
  c.has[1] = n1 >= 3;
  if (!c.has[0] && !c.has[1]) return c;
  const double h0 = c.has[0] ? 1 : 0, h1 = c.has[1] ? 1 : 0;
  {
    double S[13];
    kasa_sums(P, h0, h1, S);
    double A[4][4] = {{4 * S[0], 4 * S[1], 2 * S[5], 2 * S[6]},
                      {4 * S[1], 4 * S[2], 2 * S[7], 2 * S[8]},
                      {2 * S[5], 2 * S[7], S[11], 0},
                      {2 * S[6], 2 * S[8], 0, S[12]}};
    double rhs[4] = {2 * S[3], 2 * S[4], S[9], S[10]};
    for (int k = 0; k < 2; ++k)
      if (!c.has[k]) A[2 + k][2 + k] = 1;  // unused radius: keep the system regular
    double sol[4];
    if (!solve4(A, rhs, sol)) return c;
    c.a = sol[0];
    c.b = sol[1];
    for (int k = 0; k < 2; ++k) {
      const double r2 = sol[2 + k] + c.a * c.a + c.b * c.b;
      c.r[k] = r2 > 0 ? std::sqrt(r2) : 0;
    }
  }
  for (int it = 0; it < gauss_newton_steps; ++it) {
    double S[13];
    gn_sums(P, h0, h1, c.a, c.b, c.r[0], c.r[1], S);
    double J[4][4] = {{S[0], S[1], S[5], S[6]},
                      {S[1], S[2], S[7], S[8]},
                      {S[5], S[7], S[11], 0},
                      {S[6], S[8], 0, S[12]}};
    for (int k = 0; k < 2; ++k)
      if (!c.has[k]) J[2 + k][2 + k] = 1;
    double mg[4] = {-S[3], -S[4], -S[9], -S[10]};
    double delta[4];
    if (!solve4(J, mg, delta)) break;
    c.a += delta[0];
    c.b += delta[1];
    c.r[0] += delta[2];
    c.r[1] += delta[3];
    if (std::abs(delta[0]) + std::abs(delta[1]) < 1e-4) break;
  }
  c.ok = std::isfinite(c.a) && std::isfinite(c.b);
  return c;
}

// Fits concentric circles with iterative outlier rejection (a neighbour's
// ring, a distractor or demosaic fringes spoil some rays).
void robust_fit(Pass& pass, double radius, double ox, double oy, int max_rounds) {
  static thread_local PointColumns P;
  static thread_local std::vector<double> abs_res, all_res;
  static thread_local std::vector<unsigned char> kind;
  const size_t m = pass.pts.size();
  P.n = (m + 3) & ~size_t(3);
  P.x.resize(P.n);
  P.y.resize(P.n);
  P.k1.resize(P.n);
  P.in.resize(P.n);
  kind.resize(m);
  P.count[0] = P.count[1] = 0;
  for (size_t i = 0; i < m; ++i) {
    const EdgePoint& p = pass.pts[i];
    P.x[i] = p.x - ox;
    P.y[i] = p.y - oy;
    P.k1[i] = p.kind == 1 ? 1.0 : 0.0;
    P.in[i] = p.inlier ? 1.0 : 0.0;
    kind[i] = static_cast<unsigned char>(p.kind);
    P.count[p.kind] += p.inlier;
  }
  for (size_t i = m; i < P.n; ++i) P.x[i] = P.y[i] = P.k1[i] = P.in[i] = 0.0;
  all_res.resize(P.n);
  abs_res.resize(m);
  // Algebraic fits while the inliers settle, geometric steps once they have.
  for (int it = 0; it < max_rounds; ++it) {
    Circle c = fit_concentric_columns(P, 0);
    if (!c.ok) {
      pass.circle = c;
      break;
    }
    pass.circle = c;
#ifdef MRT_RING_AVX2
    if (cpu_has_avx2())
      abs_residuals_avx2(P, c, all_res.data());
    else
#endif
      abs_residuals_scalar(P, c, all_res.data());
    size_t used = 0;
    for (size_t i = 0; i < m; ++i) {
      abs_res[used] = all_res[i];
      used += P.in[i] > 0 && c.has[kind[i]];
    }
    // The floor keeps sub-pixel noise from thinning the inliers; the cap
    // keeps a neighbour's ring (>= 0.16 R away) out even on a poor first fit.
    const double floor_thr = 0.35, cap_thr = std::max(floor_thr, 0.12 * radius);
    const double med =
        used ? median_or_clamped(abs_res.data(), used, floor_thr / (3.0 * 1.4826), cap_thr / (3.0 * 1.4826)) : 0.0;
    const double sigma = 1.4826 * med;
    const double thr = std::clamp(3.0 * sigma, floor_thr, cap_thr);
    bool changed = false;
    P.count[0] = P.count[1] = 0;
    for (size_t i = 0; i < m; ++i) {
      const int k = kind[i];
      const bool in = c.has[k] && all_res[i] < thr;
      changed |= in != (P.in[i] > 0);
      P.in[i] = in ? 1.0 : 0.0;
      P.count[k] += in;
    }
    if (!changed) break;
  }
  if (pass.circle.ok) {
    const Circle c = fit_concentric_columns(P, 2);
    if (c.ok) pass.circle = c;
  }
  pass.circle.a += ox;
  pass.circle.b += oy;
  for (size_t i = 0; i < m; ++i) pass.pts[i].inlier = P.in[i] > 0;
}

// 64 rays between 0.6 R and 1.35 R, every half pixel, from (ox, oy), and
// the robust fit of their edge points.
Pass narrow_pass(const cv::Mat& ringness, const cv::Rect& inside, double radius, double ox, double oy) {
  Pass pass = cast_rays(ringness, inside, radius, ox, oy, 0.6 * radius, 1.35 * radius, 1, 0.5);
  robust_fit(pass, radius, ox, oy, 5);
  return pass;
}

}  // namespace

void ringness_image(const cv::Mat& bgr, int color, cv::Mat& out) {
  // Saturating 8-bit arithmetic: negative ringness (the other colours) is
  // as good as 0 for finding the ring, and OpenCV vectorises all of it.
  static thread_local cv::Mat planes[3], others, diff;
  cv::split(bgr, planes);
  const int ring = color == 1 ? 0 : 2;  // B or R plane
  cv::max(planes[1], planes[color == 1 ? 2 : 0], others);
  cv::subtract(planes[ring], others, diff);
  diff.convertTo(out, CV_32F);
}


namespace {

// Colours of a pattern's 2 x 2 block, row-major: 0 R, 1 G, 2 B.
const int kBayerLayout[4][4] = {{1, 0, 2, 1}, {0, 1, 1, 2}, {2, 1, 1, 0}, {1, 2, 0, 1}};

// One interior row y, columns [x0, x1), one pixel at a time.
void ringness_row_scalar(const cv::Mat& raw, const int* layout, int ring_colour, int y, int x0, int x1,
                         float* out) {
  const uint8_t* up = raw.ptr<uint8_t>(y - 1);
  const uint8_t* mid = raw.ptr<uint8_t>(y);
  const uint8_t* dn = raw.ptr<uint8_t>(y + 1);
  for (int x = x0; x < x1; ++x) {
    const int site = layout[(y & 1) * 2 + (x & 1)];
    int rgb[3];
    if (site == 1) {
      const int hc = layout[(y & 1) * 2 + ((x + 1) & 1)];  // colour of the row's other sites
      rgb[1] = mid[x];
      rgb[hc] = (mid[x - 1] + mid[x + 1] + 1) >> 1;
      rgb[2 - hc] = (up[x] + dn[x] + 1) >> 1;
    } else {
      rgb[site] = mid[x];
      rgb[1] = (mid[x - 1] + mid[x + 1] + up[x] + dn[x] + 2) >> 2;
      rgb[2 - site] = (up[x - 1] + up[x + 1] + dn[x - 1] + dn[x + 1] + 2) >> 2;
    }
    const int others = std::max(rgb[1], rgb[2 - ring_colour]);
    out[x] = static_cast<float>(std::max(0, rgb[ring_colour] - others));
  }
}

#ifdef MRT_RING_AVX2
// Sixteen pixels of row y from column x (x - 1 and x + 16 must exist).
__attribute__((target("avx2,fma"))) void ringness_row_avx2(const cv::Mat& raw, const int* layout,
                                                           int ring_colour, int y, int x0, int x1,
                                                           float* out) {
  const uint8_t* up = raw.ptr<uint8_t>(y - 1);
  const uint8_t* mid = raw.ptr<uint8_t>(y);
  const uint8_t* dn = raw.ptr<uint8_t>(y + 1);
  const int even = layout[(y & 1) * 2], odd = layout[(y & 1) * 2 + 1];
  const int xc = even == 1 ? odd : even;  // the row's R or B colour
  const bool g_even = even == 1;
  const bool row_has_ring = xc == ring_colour;
#define MRT_LOAD16(p) _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)))
  const __m256i one = _mm256_set1_epi16(1), two = _mm256_set1_epi16(2), zero = _mm256_setzero_si256();
  // Lane l holds column x + l; x is even in every chunk but maybe the last.
  const __m256i lane_odd = _mm256_set_epi16(-1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0);
  for (int x = x0; x < x1; x += 16) {
    if (x + 16 > x1) x = x1 - 16;  // overlap the last chunk (same values)
    const __m256i L = MRT_LOAD16(mid + x - 1), C = MRT_LOAD16(mid + x), Rr = MRT_LOAD16(mid + x + 1);
    const __m256i U = MRT_LOAD16(up + x), D = MRT_LOAD16(dn + x);
    const __m256i UL = MRT_LOAD16(up + x - 1), UR = MRT_LOAD16(up + x + 1);
    const __m256i DL = MRT_LOAD16(dn + x - 1), DR = MRT_LOAD16(dn + x + 1);
    const __m256i lr = _mm256_add_epi16(L, Rr), ud = _mm256_add_epi16(U, D);
    const __m256i horiz = _mm256_srli_epi16(_mm256_add_epi16(lr, one), 1);
    const __m256i vert = _mm256_srli_epi16(_mm256_add_epi16(ud, one), 1);
    const __m256i cross = _mm256_srli_epi16(_mm256_add_epi16(_mm256_add_epi16(lr, ud), two), 2);
    const __m256i diag = _mm256_srli_epi16(
        _mm256_add_epi16(_mm256_add_epi16(_mm256_add_epi16(UL, UR), _mm256_add_epi16(DL, DR)), two), 2);
    __m256i g_ring, g_oth, x_ring, x_oth;
    if (row_has_ring) {
      g_ring = horiz;
      g_oth = _mm256_max_epi16(C, vert);
      x_ring = C;
      x_oth = _mm256_max_epi16(cross, diag);
    } else {
      g_ring = vert;
      g_oth = _mm256_max_epi16(C, horiz);
      x_ring = diag;
      x_oth = _mm256_max_epi16(cross, C);
    }
    const __m256i g_val = _mm256_max_epi16(zero, _mm256_sub_epi16(g_ring, g_oth));
    const __m256i x_val = _mm256_max_epi16(zero, _mm256_sub_epi16(x_ring, x_oth));
    // G sites are the lanes whose column parity is g_even ? even : odd.
    const bool flip = ((x & 1) != 0) != !g_even;  // lane 0 is a G site when !flip
    const __m256i g_lanes = flip ? lane_odd : _mm256_xor_si256(lane_odd, _mm256_set1_epi16(-1));
    const __m256i v = _mm256_blendv_epi8(x_val, g_val, g_lanes);
    const __m256 lo = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm256_castsi256_si128(v)));
    const __m256 hi = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm256_extracti128_si256(v, 1)));
    _mm256_storeu_ps(out + x, lo);
    _mm256_storeu_ps(out + x + 8, hi);
  }
#undef MRT_LOAD16
}
#endif

}  // namespace

void ringness_from_mosaic(const cv::Mat& raw, mrt_bayer pattern, int color, cv::Mat& out,
                          const cv::Rect* roi) {
  out.create(raw.size(), CV_32F);
  const int w = raw.cols, h = raw.rows;
  if (raw.empty() || raw.type() != CV_8UC1) {
    out.setTo(0);
    return;
  }
  const int* layout = kBayerLayout[std::clamp(static_cast<int>(pattern), 0, 3)];
  const int ring_colour = color == 1 ? 2 : 0;
  const cv::Rect all(0, 0, w, h);
  const cv::Rect box = roi ? (*roi & all) : all;
  if (box.empty()) return;
  // The crop's outer pixels are 0 (their demosaic would be extrapolated).
  const int ya = std::max(box.y, 1), yb = std::min(box.y + box.height, h - 1);
  const int xa = std::max(box.x, 1), xb = std::min(box.x + box.width, w - 1);
  if (box.y == 0) std::fill(out.ptr<float>(0) + box.x, out.ptr<float>(0) + box.x + box.width, 0.0f);
  if (h > 1 && box.y + box.height == h)
    std::fill(out.ptr<float>(h - 1) + box.x, out.ptr<float>(h - 1) + box.x + box.width, 0.0f);
  for (int y = ya; y < yb; ++y) {
    float* o = out.ptr<float>(y);
    if (box.x == 0) o[0] = 0;
    if (box.x + box.width == w) o[w - 1] = 0;
    if (xb <= xa) continue;
#ifdef MRT_RING_AVX2
    if (xb - xa >= 16 && cpu_has_avx2()) {
      ringness_row_avx2(raw, layout, ring_colour, y, xa, xb, o);
      continue;
    }
#endif
    ringness_row_scalar(raw, layout, ring_colour, y, xa, xb, o);
  }
}

cv::Rect near_ring_box(double cx, double cy, double radius) {
  // Narrow rays reach 1.35 R from an origin at most 0.2 R from the start,
  // and bilinear sampling one pixel beyond.
  const double reach = 1.55 * radius + 2;
  const int x0 = static_cast<int>(std::floor(cx - reach)), y0 = static_cast<int>(std::floor(cy - reach));
  const int x1 = static_cast<int>(std::ceil(cx + reach)), y1 = static_cast<int>(std::ceil(cy + reach));
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

RingFit fit_ring(const cv::Mat& ringness, const cv::Rect& valid, double radius, double cx,
                 double cy, bool wide_search) {
  RingFit fit;
  fit.rays_total = kRays;
  if (ringness.empty() || ringness.type() != CV_32F || !(radius > 1) || !std::isfinite(cx) ||
      !std::isfinite(cy))
    return fit;
  const cv::Rect inside = valid & cv::Rect(0, 0, ringness.cols, ringness.rows);
  if (inside.width < 4 || inside.height < 4) return fit;

  // The detector's centre is usually within a pixel or two (mean 0.55 px,
  // 0.4 % beyond 3 px on the shared sets): one narrow pass from it mostly
  // suffices. Narrow rays start at 0.6 R, inside the ring's inner edge
  // (0.84 R) for any start within ~0.2 R, so a fit that stays that close is
  // trusted; anything else takes the wide search below.
  Pass pass = narrow_pass(ringness, inside, radius, cx, cy);
  const bool near_start = pass.circle.ok && std::hypot(pass.circle.a - cx, pass.circle.b - cy) < 0.2 * radius;
  if (!near_start && !wide_search) {
    fit.needs_wide = true;
    return fit;
  }
  if (!near_start) {
    // Wide first pass: the coarse centre may be ~0.4 R off.
    pass = cast_rays(ringness, inside, radius, cx, cy, 0.3 * radius, 1.8 * radius, 2, 0.8);
    robust_fit(pass, radius, cx, cy, 3);
    if (!pass.circle.ok) return fit;
  }
  // Narrow passes from the fitted centre: rays now cross the ring at right
  // angles and see less of any neighbour. Rays need not start exactly at the
  // centre (edge points lie on the circle from any origin inside it), and a
  // start a pixel off tilts them by under 5 degrees at R >= 13: only larger
  // shifts earn a new pass.
  const double redo = std::max(0.3, 0.07 * radius);
  for (int it = near_start ? 1 : 0; it < 2; ++it) {
    const double ox = pass.circle.a, oy = pass.circle.b;
    if (it > 0 && std::hypot(ox - pass.origin_x, oy - pass.origin_y) < redo) break;
    if (std::hypot(ox - cx, oy - cy) > 1.2 * radius) return fit;
    Pass next = narrow_pass(ringness, inside, radius, ox, oy);
    if (!next.circle.ok) return fit;
    pass = std::move(next);
  }

  const Circle& c = pass.circle;
  fit.cx = c.a;
  fit.cy = c.b;
  fit.r_inner = c.has[0] ? c.r[0] : 0;
  fit.r_outer = c.has[1] ? c.r[1] : 0;
  fit.level = pass.level;
  fit.rays_visible = pass.visible;
  double ss = 0;
  int n = 0;
  std::array<bool, kRays> good{};
  for (const EdgePoint& p : pass.pts) {
    if (!p.inlier) continue;
    const double r = residual_of(p, c);
    ss += r * r;
    ++n;
    if (p.kind == 0) good[p.ray] = true;
  }
  fit.residual = n ? std::sqrt(ss / n) : 0;
  fit.rays_good = static_cast<int>(std::count(good.begin(), good.end(), true));

  // Ringness well inside the disc: ~0 for a marker, high for a solid red disc.
  double sum = 0;
  int cnt = 0;
  const double rin2 = 0.6 * radius * 0.6 * radius;
  for (int y = std::max(inside.y, static_cast<int>(c.b - 0.6 * radius));
       y <= std::min(inside.y + inside.height - 1, static_cast<int>(c.b + 0.6 * radius) + 1); ++y) {
    const float* row = ringness.ptr<float>(y);
    // Without a branch per pixel: the circle test mispredicts at every run end.
    for (int x = std::max(inside.x, static_cast<int>(c.a - 0.6 * radius));
         x <= std::min(inside.x + inside.width - 1, static_cast<int>(c.a + 0.6 * radius) + 1); ++x) {
      const bool in = (x - c.a) * (x - c.a) + (y - c.b) * (y - c.b) <= rin2;
      sum += in ? std::max(0.0f, row[x]) : 0.0f;
      cnt += in;
    }
  }
  fit.interior = cnt && pass.level > 0 ? sum / cnt / pass.level : 1;
  fit.ok = c.has[0] && fit.rays_good >= 3;
  return fit;
}

}  // namespace decode
}  // namespace mrt
