#include "decode/barcode_reader.hpp"
#include "decode/cpu_features.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#endif

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

// Signed distance (px, > 0 outside) to the pentagon, exact inside and a
// lower bound outside: enough to pick pixels well inside or well outside.
struct Pentagon {
  double nx[marker::kPentagonVertices], ny[marker::kPentagonVertices], off[marker::kPentagonVertices];
  Pentagon() {
    for (int i = 0; i < marker::kPentagonVertices; ++i) marker::pentagon_edge(i, nx[i], ny[i], off[i]);
  }
  double distance(double u, double w, double radius) const {
    double sd = -1e9;
    for (int i = 0; i < marker::kPentagonVertices; ++i) sd = std::max(sd, nx[i] * u + ny[i] * w - off[i] * radius);
    return sd;
  }
};
const Pentagon kPentagonEdges;

// Blur of the cell model, px. Overestimating it only sharpens the fit
// (a little more noise); underestimating it lets blurred cells flip, so it
// sits at the blurry end of what cameras in focus give.
constexpr double kModelBlurPx = 0.9;


#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define MRT_BARCODE_AVX2 1
// Pentagon distance in the marker frame, eight pixels at a time: the
// pentagon is symmetric about the x axis, so the max over its five edges is
// a max of three terms (back edge, top/bottom, the slanted pair).
struct PentagonTerms {
  float sx, sy, soff, half_y;
  PentagonTerms() {
    double nx, ny, off;
    marker::pentagon_edge(0, nx, ny, off);
    sx = static_cast<float>(nx);
    sy = static_cast<float>(std::abs(ny));
    soff = static_cast<float>(off);
    half_y = static_cast<float>(marker::kPentagon[1][1]);
  }
};
const PentagonTerms kPentTerms;

#define MRT_ABS8(x) _mm256_and_ps((x), _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)))
#define MRT_PENT8(u, aw, R)                                                                          \
  _mm256_max_ps(_mm256_max_ps(_mm256_sub_ps(_mm256_setzero_ps(), (u)),                               \
                              _mm256_sub_ps((aw), _mm256_set1_ps(kPentTerms.half_y * (R)))),         \
                _mm256_fmadd_ps((u), _mm256_set1_ps(kPentTerms.sx),                                  \
                                _mm256_fmsub_ps((aw), _mm256_set1_ps(kPentTerms.sy),                 \
                                                _mm256_set1_ps(kPentTerms.soff * (R)))))

// measure_levels' sums: black and white value sums and counts.
__attribute__((target("avx2,fma"))) void levels_avx2(const DiscPixels& px, float radius, float c, float s,
                                                     double& bsum, int& bn, double& wsum, int& wn) {
  const float edge = 1.0f;
  const __m256 vc = _mm256_set1_ps(c), vs = _mm256_set1_ps(s);
  const __m256 vneg_edge = _mm256_set1_ps(-edge), vedge = _mm256_set1_ps(edge);
  const __m256 vwr2 = _mm256_set1_ps((0.74f * radius) * (0.74f * radius));
  const __m256 bx0 = _mm256_set1_ps(static_cast<float>(marker::kBarcodeX0) * radius - edge);
  const __m256 bx1 = _mm256_set1_ps(static_cast<float>(marker::kBarcodeX1) * radius + edge);
  const __m256 by = _mm256_set1_ps(static_cast<float>(marker::kBarcodeHalfY) * radius + edge);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  __m256 vb = zero, vbn = zero, vw = zero, vwn = zero;
  const int n = static_cast<int>(px.value.size());
  for (int i = 0; i < n; i += 8) {
    const __m256 dx = _mm256_loadu_ps(px.dx.data() + i), dy = _mm256_loadu_ps(px.dy.data() + i);
    const __m256 v = _mm256_loadu_ps(px.value.data() + i);
    const __m256 real = _mm256_cmp_ps(_mm256_loadu_ps(px.weight.data() + i), zero, _CMP_GT_OQ);
    const __m256 u = _mm256_fmadd_ps(dx, vc, _mm256_mul_ps(dy, vs));
    const __m256 w = _mm256_fmsub_ps(dy, vc, _mm256_mul_ps(dx, vs));
    const __m256 aw = MRT_ABS8(w);
    const __m256 sd = MRT_PENT8(u, aw, radius);
    const __m256 black = _mm256_and_ps(real, _mm256_cmp_ps(sd, vneg_edge, _CMP_LT_OQ));
    const __m256 r2 = _mm256_fmadd_ps(dx, dx, _mm256_mul_ps(dy, dy));
    const __m256 near_bar = _mm256_and_ps(
        _mm256_and_ps(_mm256_cmp_ps(u, bx0, _CMP_GT_OQ), _mm256_cmp_ps(u, bx1, _CMP_LT_OQ)),
        _mm256_cmp_ps(aw, by, _CMP_LT_OQ));
    const __m256 white = _mm256_andnot_ps(
        near_bar, _mm256_and_ps(real, _mm256_and_ps(_mm256_cmp_ps(sd, vedge, _CMP_GE_OQ),
                                                    _mm256_cmp_ps(r2, vwr2, _CMP_LE_OQ))));
    vb = _mm256_add_ps(vb, _mm256_and_ps(black, v));
    vbn = _mm256_add_ps(vbn, _mm256_and_ps(black, one));
    vw = _mm256_add_ps(vw, _mm256_and_ps(white, v));
    vwn = _mm256_add_ps(vwn, _mm256_and_ps(white, one));
  }
  alignas(32) float t[4][8];
  _mm256_store_ps(t[0], vb);
  _mm256_store_ps(t[1], vbn);
  _mm256_store_ps(t[2], vw);
  _mm256_store_ps(t[3], vwn);
  double r[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < 8; ++l) r[k] += t[k][l];
  bsum = r[0];
  bn = static_cast<int>(r[1] + 0.5);
  wsum = r[2];
  wn = static_cast<int>(r[3] + 0.5);
}

// read_barcode's normal equations: the 21 upper entries of A (row-major
// p <= q) and the 6 of rhs, and the number of pixels used.
__attribute__((target("avx2,fma"))) int barcode_sums_avx2(const DiscPixels& px, float radius, float c,
                                                          float s, float white, float inv_span,
                                                          float inv_width, double A[21], double rhs[6]) {
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), half = _mm256_set1_ps(0.5f);
  const __m256 three = _mm256_set1_ps(3.0f), two = _mm256_set1_ps(2.0f);
  const __m256 vc = _mm256_set1_ps(c), vs = _mm256_set1_ps(s), vinvw = _mm256_set1_ps(inv_width);
  const __m256 vwhite = _mm256_set1_ps(white), vinv_span = _mm256_set1_ps(inv_span);
  const __m256 vr2max = _mm256_set1_ps((0.74f * radius) * (0.74f * radius));
  const __m256 vulo = _mm256_set1_ps(-0.82f * radius), vuhi = _mm256_set1_ps(-0.08f * radius);
  const __m256 vwmax = _mm256_set1_ps(0.28f * radius);
  const float ue[4] = {-0.16f * radius, -0.36f * radius, -0.56f * radius, -0.76f * radius};
  const float we[3] = {-0.2f * radius, 0.0f, 0.2f * radius};
#define MRT_PHI8(out, z)                                                                             \
  do {                                                                                               \
    const __m256 t_ = _mm256_min_ps(one, _mm256_max_ps(zero, _mm256_fmadd_ps((z), vinvw, half)));   \
    (out) = _mm256_mul_ps(_mm256_mul_ps(t_, t_), _mm256_fnmadd_ps(two, t_, three));                 \
  } while (0)
  __m256 acc[27];
  for (int k = 0; k < 27; ++k) acc[k] = zero;
  __m256 vused = zero;
  const int n = static_cast<int>(px.value.size());
  for (int i = 0; i < n; i += 8) {
    const __m256 dx = _mm256_loadu_ps(px.dx.data() + i), dy = _mm256_loadu_ps(px.dy.data() + i);
    const __m256 real = _mm256_cmp_ps(_mm256_loadu_ps(px.weight.data() + i), zero, _CMP_GT_OQ);
    const __m256 r2 = _mm256_fmadd_ps(dx, dx, _mm256_mul_ps(dy, dy));
    const __m256 u = _mm256_fmadd_ps(dx, vc, _mm256_mul_ps(dy, vs));
    const __m256 w = _mm256_fmsub_ps(dy, vc, _mm256_mul_ps(dx, vs));
    const __m256 aw = MRT_ABS8(w);
    const __m256 m = _mm256_and_ps(
        _mm256_and_ps(real, _mm256_cmp_ps(r2, vr2max, _CMP_LE_OQ)),
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(u, vulo, _CMP_GE_OQ), _mm256_cmp_ps(u, vuhi, _CMP_LE_OQ)),
                      _mm256_cmp_ps(aw, vwmax, _CMP_LE_OQ)));
    if (_mm256_testz_ps(m, m)) continue;
    __m256 eu[4], ew[3];
    for (int k = 0; k < 4; ++k) MRT_PHI8(eu[k], _mm256_sub_ps(u, _mm256_set1_ps(ue[k])));
    for (int k = 0; k < 3; ++k) MRT_PHI8(ew[k], _mm256_sub_ps(w, _mm256_set1_ps(we[k])));
    __m256 K[6];
    for (int b = 0; b < 6; ++b) {
      const int col = b % 3, row = b / 3;
      K[b] = _mm256_and_ps(m, _mm256_mul_ps(_mm256_sub_ps(eu[col + 1], eu[col]), _mm256_sub_ps(ew[row], ew[row + 1])));
    }
    const __m256 sd = MRT_PENT8(u, aw, radius);
    __m256 pent;
    MRT_PHI8(pent, _mm256_sub_ps(zero, sd));
    const __m256 d = _mm256_fmsub_ps(_mm256_sub_ps(vwhite, _mm256_loadu_ps(px.value.data() + i)), vinv_span, pent);
    int e = 0;
    for (int p = 0; p < 6; ++p) {
      for (int q = p; q < 6; ++q, ++e) acc[e] = _mm256_fmadd_ps(K[p], K[q], acc[e]);
      acc[21 + p] = _mm256_fmadd_ps(K[p], d, acc[21 + p]);
    }
    vused = _mm256_add_ps(vused, _mm256_and_ps(m, one));
  }
#undef MRT_PHI8
  alignas(32) float t[8];
  for (int k = 0; k < 27; ++k) {
    _mm256_store_ps(t, acc[k]);
    double sum = 0;
    for (int l = 0; l < 8; ++l) sum += t[l];
    if (k < 21) A[k] = sum;
    else rhs[k - 21] = sum;
  }
  _mm256_store_ps(t, vused);
  double used = 0;
  for (int l = 0; l < 8; ++l) used += t[l];
  return static_cast<int>(used + 0.5);
}
#undef MRT_ABS8
#undef MRT_PENT8
#endif
// Solves the symmetric positive definite 6 x 6 system A x = b by Cholesky
// (A is regularised, so a failing pivot means a degenerate read): cv::solve's
// general path cost as much as all of read_barcode's sums.
bool solve_spd6(const cv::Matx66d& A, const cv::Vec6d& b, double x[6]) {
  double L[6][6] = {};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      double sum = A(i, j);
      for (int k = 0; k < j; ++k) sum -= L[i][k] * L[j][k];
      if (i == j) {
        if (!(sum > 1e-12)) return false;
        L[i][i] = std::sqrt(sum);
      } else {
        L[i][j] = sum / L[j][j];
      }
    }
  }
  double y[6];
  for (int i = 0; i < 6; ++i) {
    double sum = b[i];
    for (int k = 0; k < i; ++k) sum -= L[i][k] * y[k];
    y[i] = sum / L[i][i];
  }
  for (int i = 5; i >= 0; --i) {
    double sum = y[i];
    for (int k = i + 1; k < 6; ++k) sum -= L[k][i] * x[k];
    x[i] = sum / L[i][i];
  }
  return true;
}

}  // namespace

MarkerLevels measure_levels(const DiscPixels& px, double radius, double heading) {
  MarkerLevels lv;
  if (px.count == 0 || !(radius > 1)) return lv;
  const double c = std::cos(heading), s = std::sin(heading);
  // Margins of ~1 px keep blurred edges out of both.
  const double edge = 1.0;
  double bsum = 0, wsum = 0;
  int bn = 0, wn = 0;
  const double white_r2 = (0.74 * radius) * (0.74 * radius);
#ifdef MRT_BARCODE_AVX2
  const bool fast = cpu_has_avx2() && px.value.size() % 8 == 0;
  if (fast)
    levels_avx2(px, static_cast<float>(radius), static_cast<float>(c), static_cast<float>(s), bsum, bn, wsum, wn);
#else
  const bool fast = false;
#endif
  for (size_t i = 0; i < (fast ? 0 : px.count); ++i) {
    const double u = px.dx[i] * c + px.dy[i] * s, w = -px.dx[i] * s + px.dy[i] * c;
    const double sd = kPentagonEdges.distance(u, w, radius);
    if (sd < -edge) {
      bsum += px.value[i];
      ++bn;
      continue;
    }
    if (sd < edge || px.dx[i] * px.dx[i] + px.dy[i] * px.dy[i] > white_r2) continue;
    const bool near_barcode = u > marker::kBarcodeX0 * radius - edge &&
                              u < marker::kBarcodeX1 * radius + edge &&
                              std::abs(w) < marker::kBarcodeHalfY * radius + edge;
    if (near_barcode) continue;
    wsum += px.value[i];
    ++wn;
  }
  if (bn < 3 || wn < 6) return lv;
  lv.black = bsum / bn;
  lv.white = wsum / wn;
  lv.ok = true;
  return lv;
}

BarcodeRead read_barcode(const DiscPixels& px, double radius, double heading,
                         const MarkerLevels& levels) {
  BarcodeRead out;
  if (px.count == 0 || !(radius > 1) || !levels.ok) return out;
  const double c = std::cos(heading), s = std::sin(heading);
  out.black = levels.black;
  out.white = levels.white;
  const double span = out.white - out.black;
  if (!(span > 10)) return out;
  const double inv_span = 1.0 / span;

  // Cells are only ~2.6 px wide at R = 13, so blur mixes neighbours: a
  // lone black cell among white ones may average below half darkness. So
  // the darkness of the barcode area is fitted as pentagon + sum of x_b *
  // (cell b blurred by a Gaussian), least squares over x, and x_b > 0.5 is
  // a black cell. Pixels near the ring are left out (in the raw mosaic the
  // red ring looks dark at green and blue sites).
  const double sigma = kModelBlurPx;
  // The Gaussian CDF as a smoothstep of the same slope at 0 (error < 0.02,
  // far below what the guessed blur costs; no transcendental calls).
  const double width = sigma * std::sqrt(2 * M_PI) * 1.5;
  const double inv_width = 1.0 / width;
  auto phi = [inv_width](double z) {
    const double t = std::clamp(z * inv_width + 0.5, 0.0, 1.0);
    return t * t * (3 - 2 * t);
  };
  const double u_edges[4] = {-0.16 * radius, -0.36 * radius, -0.56 * radius, -0.76 * radius};
  const double w_edges[3] = {-0.2 * radius, 0.0, 0.2 * radius};
  const double ulo = -0.82 * radius, uhi = -0.08 * radius, wmax = 0.28 * radius;
  const double r2max = (0.74 * radius) * (0.74 * radius);
  cv::Matx66d A = cv::Matx66d::zeros();
  cv::Vec6d rhs(0, 0, 0, 0, 0, 0);
  int used = 0;
#ifdef MRT_BARCODE_AVX2
  const bool fast = cpu_has_avx2() && px.value.size() % 8 == 0;
  if (fast) {
    double upper[21], r6[6];
    used = barcode_sums_avx2(px, static_cast<float>(radius), static_cast<float>(c), static_cast<float>(s),
                             static_cast<float>(out.white), static_cast<float>(inv_span),
                             static_cast<float>(inv_width), upper, r6);
    int e = 0;
    for (int p = 0; p < marker::kCells; ++p) {
      for (int q = p; q < marker::kCells; ++q) A(p, q) = upper[e++];
      rhs[p] = r6[p];
    }
  }
#else
  const bool fast = false;
#endif
  for (size_t i = 0; i < (fast ? 0 : px.count); ++i) {
    const double dx = px.dx[i], dy = px.dy[i];
    if (dx * dx + dy * dy > r2max) continue;
    const double u = dx * c + dy * s, w = -dx * s + dy * c;
    if (u < ulo || u > uhi || std::abs(w) > wmax) continue;
    double eu[4], ew[3];
    for (int k = 0; k < 4; ++k) eu[k] = phi(u - u_edges[k]);
    for (int k = 0; k < 3; ++k) ew[k] = phi(w - w_edges[k]);
    double K[marker::kCells];
    for (int b = 0; b < marker::kCells; ++b) {
      const int col = b % 3, row = b / 3;
      K[b] = (eu[col + 1] - eu[col]) * (ew[row] - ew[row + 1]);
    }
    // The distance is at least -u (the back edge): far enough behind the
    // pentagon its blurred darkness is exactly 0.
    const double pent = u <= -0.5 * width ? 0.0 : phi(-kPentagonEdges.distance(u, w, radius));
    const double d = (out.white - px.value[i]) * inv_span - pent;
    for (int p = 0; p < marker::kCells; ++p) {
      for (int q = p; q < marker::kCells; ++q) A(p, q) += K[p] * K[q];
      rhs[p] += K[p] * d;
    }
    ++used;
  }
  for (int p = 0; p < marker::kCells; ++p)
    for (int q = 0; q < p; ++q) A(p, q) = A(q, p);
  if (used < 12) return out;
  // A weak pull towards "undecided" keeps cells with few pixels (frame
  // border) from blowing up.
  double trace = 0;
  for (int b = 0; b < marker::kCells; ++b) trace += A(b, b);
  const double lambda = 0.02 * trace / marker::kCells;
  for (int b = 0; b < marker::kCells; ++b) {
    A(b, b) += lambda;
    rhs[b] += 0.5 * lambda;
  }
  double x[marker::kCells];
  if (!solve_spd6(A, rhs, x)) return out;
  out.id = 0;
  out.margin = 0.5;
  for (int bit = 0; bit < marker::kCells; ++bit) {
    out.darkness[bit] = x[bit];
    if (x[bit] > 0.5) out.id |= 1 << bit;
    out.margin = std::min(out.margin, std::abs(x[bit] - 0.5));
  }
  out.ok = true;
  return out;
}

}  // namespace decode
}  // namespace mrt
