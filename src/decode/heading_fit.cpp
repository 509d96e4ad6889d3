#include "decode/heading_fit.hpp"
#include "decode/cpu_features.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#endif

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

// Half-width (px) of the template's edge ramps: about the optical blur, so
// the match varies smoothly with the angle and its peak is sub-degree.
constexpr float kSoftEdge = 0.8f;

double wrap_angle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

// Successive parabolic interpolation around `a`: a vertex step when `a` is
// a local maximum of the three samples, an uphill step otherwise; after a
// vertex step the spacing h is multiplied by `shrink`.
HeadingFit parabolic_peak(const DiscPixels& px, double radius, int id, double a, double h,
                          int rounds, double shrink) {
  double f0 = marker_match(px, radius, a, id);
  for (int r = 0, moves = 0; r < rounds && moves < 3 * rounds; ++moves) {
    const double fm = marker_match(px, radius, a - h, id), fp = marker_match(px, radius, a + h, id);
    if (fm > f0 || fp > f0) {
      a += fp > fm ? h : -h;
      f0 = std::max(fm, fp);
      continue;
    }
    const double denom = fm - 2 * f0 + fp;
    if (denom < 0) {
      const double na = a + 0.5 * h * (fm - fp) / denom;
      const double fn = marker_match(px, radius, na, id);
      if (fn >= f0) {
        a = na;
        f0 = fn;
      }
    }
    h *= shrink;
    ++r;
  }
  HeadingFit fit;
  fit.heading = wrap_angle(a);
  fit.score = f0;
  fit.ok = std::isfinite(fit.heading) && std::isfinite(f0);
  return fit;
}

// Weighted sums over the disc pixels of the model darkness t (pentagon,
// plus the cells of `id` when id >= 0) and the seen darkness v (0 white,
// 1 black, from the disc's levels).
struct MatchSums {
  double w = 0, match = 0;         // sum of weights; of (2t - 1)(v - 1/2)
  double t = 0, tt = 0, v = 0, vv = 0, tv = 0;
};

// The pentagon is symmetric about the marker's x axis, so in the marker
// frame (u, w) its signed distance is the max of three terms: the back edge
// -u, the top/bottom edges |w| - 0.46 R and the two slanted edges
// n . (u, |w|) - off.
struct PentagonTerms {
  double sx, sy, soff;  // slanted edge, ny >= 0
  double half_y;        // top/bottom edge offset (0.46)
  PentagonTerms() {
    double nx, ny, off;
    marker::pentagon_edge(0, nx, ny, off);
    sx = nx;
    sy = std::abs(ny);
    soff = off;
    half_y = marker::kPentagon[1][1];
  }
};
const PentagonTerms kPent;

// `full`: the whole marker of `id`, else the pentagon with the barcode
// masked; `stats`: also the sums the correlation needs.
template <bool full, bool stats>
MatchSums accumulate_t(const DiscPixels& px, double radius, double heading, int id) {
  MatchSums out;
  const double span = px.white - px.black;
  if (px.count == 0 || !(span > 0) || !(radius > 0)) return out;
  const double c = std::cos(heading), s = std::sin(heading);
  // Distances pre-scaled by 1 / (2 soft edge) so the ramp is a plain clamp:
  // dark = clamp(0.5 - sd / (2 soft edge)).
  const float inv2s = 1.0f / (2 * kSoftEdge);
  const float fc = static_cast<float>(c * inv2s), fs = static_cast<float>(s * inv2s);
  const float psx = static_cast<float>(kPent.sx), psy = static_cast<float>(kPent.sy);
  const float psoff = static_cast<float>(kPent.soff * radius * inv2s);
  const float phy = static_cast<float>(kPent.half_y * radius * inv2s);
  // Cells in the scaled marker frame: column ramps clamp(0.5 + hc - |u - cu|),
  // row ramps likewise in w.
  const float half_cell = static_cast<float>(0.5 * marker::kCellSide * radius * inv2s);
  float cu[3], cw[2];
  for (int col = 0; col < 3; ++col) cu[col] = static_cast<float>(marker::cell_centre_x(col) * radius * inv2s);
  for (int row = 0; row < 2; ++row) cw[row] = static_cast<float>(marker::cell_centre_y(3 * row) * radius * inv2s);
  const int bits = full ? (id & 63) : 0;
  const float mx0 = static_cast<float>((marker::kBarcodeX0 - 0.04) * radius * inv2s);
  const float mx1 = static_cast<float>((marker::kBarcodeX1 + 0.04) * radius * inv2s);
  const float my = static_cast<float>((marker::kBarcodeHalfY + 0.04) * radius * inv2s);
  const float white = static_cast<float>(px.white), inv_span = static_cast<float>(1.0 / span);

  const float* dxs = px.dx.data();
  const float* dys = px.dy.data();
  const float* vs = px.value.data();
  const float* ws = px.weight.data();
  const int n = static_cast<int>(px.value.size());
#if CV_SIMD128
  // Four pixels at a time: this loop is most of the decoder's cost.
  using V = cv::v_float32x4;
  const V zero = cv::v_setzero_f32(), one = cv::v_setall_f32(1.0f), half = cv::v_setall_f32(0.5f);
  const V vfc = cv::v_setall_f32(fc), vfs = cv::v_setall_f32(fs), vwhite = cv::v_setall_f32(white);
  const V vinv_span = cv::v_setall_f32(inv_span);
  const V vpsx = cv::v_setall_f32(psx), vpsy = cv::v_setall_f32(psy), vpsoff = cv::v_setall_f32(psoff);
  const V vphy = cv::v_setall_f32(phy);
  const V vhalf_cell = cv::v_setall_f32(half_cell + 0.5f);
  const V vmx0 = cv::v_setall_f32(mx0), vmx1 = cv::v_setall_f32(mx1), vmy = cv::v_setall_f32(my);
  const V vcu0 = cv::v_setall_f32(cu[0]), vcu1 = cv::v_setall_f32(cu[1]), vcu2 = cv::v_setall_f32(cu[2]);
  const V vcw0 = cv::v_setall_f32(cw[0]), vcw1 = cv::v_setall_f32(cw[1]);
  V vm[marker::kCells];
  for (int b = 0; b < marker::kCells; ++b) vm[b] = cv::v_setall_f32((bits >> b) & 1 ? 1.0f : 0.0f);
  V vsum = zero, vused = zero, vt = zero, vtt = zero, vv = zero, vvv = zero, vtv = zero;
  for (int i = 0; i < n; i += 4) {
    const V dx = cv::v_load(dxs + i), dy = cv::v_load(dys + i);
    const V u = dx * vfc + dy * vfs, w = dy * vfc - dx * vfs;
    const V aw = cv::v_abs(w);
    const V sd = cv::v_max(cv::v_max(zero - u, aw - vphy), u * vpsx + aw * vpsy - vpsoff);
    V dark = cv::v_min(one, cv::v_max(zero, half - sd));
    V weight = cv::v_load(ws + i);
    if (full) {
      if (bits) {
        // Every column and row ramp, then the black cells as masked
        // products: no branches in the loop.
        const V ru0 = cv::v_min(one, cv::v_max(zero, vhalf_cell - cv::v_abs(u - vcu0)));
        const V ru1 = cv::v_min(one, cv::v_max(zero, vhalf_cell - cv::v_abs(u - vcu1)));
        const V ru2 = cv::v_min(one, cv::v_max(zero, vhalf_cell - cv::v_abs(u - vcu2)));
        const V rw0 = cv::v_min(one, cv::v_max(zero, vhalf_cell - cv::v_abs(w - vcw0)));
        const V rw1 = cv::v_min(one, cv::v_max(zero, vhalf_cell - cv::v_abs(w - vcw1)));
        const V cells = rw0 * (ru0 * vm[0] + ru1 * vm[1] + ru2 * vm[2]) +
                        rw1 * (ru0 * vm[3] + ru1 * vm[4] + ru2 * vm[5]);
        dark = cv::v_min(one, dark + cells);
      }
    } else {
      // The barcode's content is not known yet: don't care.
      const V inside = (u > vmx0) & (u < vmx1) & (aw < vmy);
      weight = cv::v_select(inside, zero, weight);
    }
    const V seen = (vwhite - cv::v_load(vs + i)) * vinv_span - half;
    const V ws_ = weight * seen;
    vsum = vsum + ws_ * (dark + dark - one);
    vused = vused + weight;
    if (stats) {
      const V wd = weight * dark;
      vt = vt + wd;
      vtt = vtt + wd * dark;
      vv = vv + ws_;
      vvv = vvv + ws_ * seen;
      vtv = vtv + wd * seen;
    }
  }
  out.match = cv::v_reduce_sum(vsum);
  out.w = cv::v_reduce_sum(vused);
  if (stats) {
    out.t = cv::v_reduce_sum(vt);
    out.tt = cv::v_reduce_sum(vtt);
    out.v = cv::v_reduce_sum(vv);
    out.vv = cv::v_reduce_sum(vvv);
    out.tv = cv::v_reduce_sum(vtv);
  }
#else
  for (int i = 0; i < n; ++i) {
    const float dx = dxs[i], dy = dys[i];
    const float u = dx * fc + dy * fs, w = dy * fc - dx * fs;
    const float aw = std::abs(w);
    const float sd = std::max(std::max(-u, aw - phy), u * psx + aw * psy - psoff);
    float dark = std::clamp(0.5f - sd, 0.0f, 1.0f);
    float weight = ws[i];
    if (full) {
      float cells = 0;
      for (int b = 0; b < marker::kCells; ++b) {
        if (!((bits >> b) & 1)) continue;
        const float ru = std::clamp(0.5f + half_cell - std::abs(u - cu[b % 3]), 0.0f, 1.0f);
        const float rw = std::clamp(0.5f + half_cell - std::abs(w - cw[b / 3]), 0.0f, 1.0f);
        cells += ru * rw;
      }
      dark = std::min(1.0f, dark + cells);
    } else if (u > mx0 && u < mx1 && aw < my) {
      weight = 0;  // the barcode's content is not known yet: don't care
    }
    const double seen = (white - vs[i]) * inv_span - 0.5f;
    out.match += weight * (2 * dark - 1) * seen;
    out.w += weight;
    if (stats) {
      out.t += weight * dark;
      out.tt += weight * dark * dark;
      out.v += weight * seen;
      out.vv += weight * seen * seen;
      out.tv += weight * dark * seen;
    }
  }
#endif
  return out;
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define MRT_HEADING_AVX2 1
// The same loop eight pixels at a time with AVX2 and FMA, for CPUs that
// have them (checked at run time; the build targets baseline x86-64).
template <bool full, bool stats>
__attribute__((target("avx2,fma"))) MatchSums accumulate_avx2(const DiscPixels& px, double radius,
                                                               double heading, int id) {
  MatchSums out;
  const double span = px.white - px.black;
  if (px.count == 0 || !(span > 0) || !(radius > 0)) return out;
  const double c = std::cos(heading), s = std::sin(heading);
  const float inv2s = 1.0f / (2 * kSoftEdge);
  const float fc = static_cast<float>(c * inv2s), fs = static_cast<float>(s * inv2s);
  const float psx = static_cast<float>(kPent.sx), psy = static_cast<float>(kPent.sy);
  const float psoff = static_cast<float>(kPent.soff * radius * inv2s);
  const float phy = static_cast<float>(kPent.half_y * radius * inv2s);
  const float half_cell = static_cast<float>(0.5 * marker::kCellSide * radius * inv2s);
  float cu[3], cw[2];
  for (int col = 0; col < 3; ++col) cu[col] = static_cast<float>(marker::cell_centre_x(col) * radius * inv2s);
  for (int row = 0; row < 2; ++row) cw[row] = static_cast<float>(marker::cell_centre_y(3 * row) * radius * inv2s);
  const int bits = full ? (id & 63) : 0;
  const float mx0 = static_cast<float>((marker::kBarcodeX0 - 0.04) * radius * inv2s);
  const float mx1 = static_cast<float>((marker::kBarcodeX1 + 0.04) * radius * inv2s);
  const float my = static_cast<float>((marker::kBarcodeHalfY + 0.04) * radius * inv2s);
  const float white = static_cast<float>(px.white), inv_span = static_cast<float>(1.0 / span);

  const float* dxs = px.dx.data();
  const float* dys = px.dy.data();
  const float* vs = px.value.data();
  const float* ws = px.weight.data();
  const int n = static_cast<int>(px.value.size());  // a multiple of kPad = 8
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), half = _mm256_set1_ps(0.5f);
  const __m256 absmask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 vfc = _mm256_set1_ps(fc), vfs = _mm256_set1_ps(fs), vwhite = _mm256_set1_ps(white);
  const __m256 vinv_span = _mm256_set1_ps(inv_span);
  const __m256 vpsx = _mm256_set1_ps(psx), vpsy = _mm256_set1_ps(psy), vpsoff = _mm256_set1_ps(psoff);
  const __m256 vphy = _mm256_set1_ps(phy), vhalf_cell = _mm256_set1_ps(half_cell + 0.5f);
  const __m256 vmx0 = _mm256_set1_ps(mx0), vmx1 = _mm256_set1_ps(mx1), vmy = _mm256_set1_ps(my);
  const __m256 vcu0 = _mm256_set1_ps(cu[0]), vcu1 = _mm256_set1_ps(cu[1]), vcu2 = _mm256_set1_ps(cu[2]);
  const __m256 vcw0 = _mm256_set1_ps(cw[0]), vcw1 = _mm256_set1_ps(cw[1]);
  __m256 vm[marker::kCells];
  for (int b = 0; b < marker::kCells; ++b) vm[b] = _mm256_set1_ps((bits >> b) & 1 ? 1.0f : 0.0f);
#define MRT_RAMP8(x) _mm256_min_ps(one, _mm256_max_ps(zero, (x)))
  __m256 vsum = zero, vused = zero, vt = zero, vtt = zero, vv = zero, vvv = zero, vtv = zero;
  for (int i = 0; i < n; i += 8) {
    const __m256 dx = _mm256_loadu_ps(dxs + i), dy = _mm256_loadu_ps(dys + i);
    const __m256 u = _mm256_fmadd_ps(dx, vfc, _mm256_mul_ps(dy, vfs));
    const __m256 w = _mm256_fmsub_ps(dy, vfc, _mm256_mul_ps(dx, vfs));
    const __m256 aw = _mm256_and_ps(w, absmask);
    const __m256 sd = _mm256_max_ps(_mm256_max_ps(_mm256_sub_ps(zero, u), _mm256_sub_ps(aw, vphy)),
                                    _mm256_fmadd_ps(u, vpsx, _mm256_fmsub_ps(aw, vpsy, vpsoff)));
    __m256 dark = MRT_RAMP8(_mm256_sub_ps(half, sd));
    __m256 weight = _mm256_loadu_ps(ws + i);
    if (full) {
      if (bits) {
        const __m256 ru0 = MRT_RAMP8(_mm256_sub_ps(vhalf_cell, _mm256_and_ps(_mm256_sub_ps(u, vcu0), absmask)));
        const __m256 ru1 = MRT_RAMP8(_mm256_sub_ps(vhalf_cell, _mm256_and_ps(_mm256_sub_ps(u, vcu1), absmask)));
        const __m256 ru2 = MRT_RAMP8(_mm256_sub_ps(vhalf_cell, _mm256_and_ps(_mm256_sub_ps(u, vcu2), absmask)));
        const __m256 rw0 = MRT_RAMP8(_mm256_sub_ps(vhalf_cell, _mm256_and_ps(_mm256_sub_ps(w, vcw0), absmask)));
        const __m256 rw1 = MRT_RAMP8(_mm256_sub_ps(vhalf_cell, _mm256_and_ps(_mm256_sub_ps(w, vcw1), absmask)));
        const __m256 row0 = _mm256_fmadd_ps(ru0, vm[0], _mm256_fmadd_ps(ru1, vm[1], _mm256_mul_ps(ru2, vm[2])));
        const __m256 row1 = _mm256_fmadd_ps(ru0, vm[3], _mm256_fmadd_ps(ru1, vm[4], _mm256_mul_ps(ru2, vm[5])));
        const __m256 cells = _mm256_fmadd_ps(rw0, row0, _mm256_mul_ps(rw1, row1));
        dark = _mm256_min_ps(one, _mm256_add_ps(dark, cells));
      }
    } else {
      const __m256 inside = _mm256_and_ps(
          _mm256_and_ps(_mm256_cmp_ps(u, vmx0, _CMP_GT_OQ), _mm256_cmp_ps(u, vmx1, _CMP_LT_OQ)),
          _mm256_cmp_ps(aw, vmy, _CMP_LT_OQ));
      weight = _mm256_andnot_ps(inside, weight);
    }
    const __m256 seen = _mm256_fmsub_ps(_mm256_sub_ps(vwhite, _mm256_loadu_ps(vs + i)), vinv_span, half);
    const __m256 ws_ = _mm256_mul_ps(weight, seen);
    vsum = _mm256_fmadd_ps(ws_, _mm256_sub_ps(_mm256_add_ps(dark, dark), one), vsum);
    vused = _mm256_add_ps(vused, weight);
    if (stats) {
      const __m256 wd = _mm256_mul_ps(weight, dark);
      vt = _mm256_add_ps(vt, wd);
      vtt = _mm256_fmadd_ps(wd, dark, vtt);
      vv = _mm256_add_ps(vv, ws_);
      vvv = _mm256_fmadd_ps(ws_, seen, vvv);
      vtv = _mm256_fmadd_ps(wd, seen, vtv);
    }
  }
#undef MRT_RAMP8
  alignas(32) float t[7][8];
  _mm256_store_ps(t[0], vsum);
  _mm256_store_ps(t[1], vused);
  if (stats) {
    _mm256_store_ps(t[2], vt);
    _mm256_store_ps(t[3], vtt);
    _mm256_store_ps(t[4], vv);
    _mm256_store_ps(t[5], vvv);
    _mm256_store_ps(t[6], vtv);
  }
  double sums[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int k = 0; k < (stats ? 7 : 2); ++k)
    sums[k] = ((t[k][0] + t[k][4]) + (t[k][1] + t[k][5])) + ((t[k][2] + t[k][6]) + (t[k][3] + t[k][7]));
  out.match = sums[0];
  out.w = sums[1];
  if (stats) {
    out.t = sums[2];
    out.tt = sums[3];
    out.v = sums[4];
    out.vv = sums[5];
    out.tv = sums[6];
  }
  return out;
}

#endif

MatchSums accumulate(const DiscPixels& px, double radius, double heading, int id, bool stats) {
#ifdef MRT_HEADING_AVX2
  if (cpu_has_avx2() && px.value.size() % 8 == 0) {
    if (id >= 0) return stats ? accumulate_avx2<true, true>(px, radius, heading, id)
                              : accumulate_avx2<true, false>(px, radius, heading, id);
    return stats ? accumulate_avx2<false, true>(px, radius, heading, id)
                 : accumulate_avx2<false, false>(px, radius, heading, id);
  }
#endif
  if (id >= 0) return stats ? accumulate_t<true, true>(px, radius, heading, id)
                            : accumulate_t<true, false>(px, radius, heading, id);
  return stats ? accumulate_t<false, true>(px, radius, heading, id)
               : accumulate_t<false, false>(px, radius, heading, id);
}

}  // namespace

double marker_match(const DiscPixels& px, double radius, double heading, int id) {
  const MatchSums m = accumulate(px, radius, heading, id, false);
  // seen - 1/2 is +-0.5 on clean black / white: a perfect match scores ~1.
  return m.w > 0 ? 2.0 * m.match / m.w : 0;
}

double marker_correlation(const DiscPixels& px, double radius, double heading, int id) {
  if (id < 0 || id > 63) return 0;
  const MatchSums m = accumulate(px, radius, heading, id, true);
  if (!(m.w > 0)) return 0;
  const double cov = m.tv - m.t * m.v / m.w, vt = m.tt - m.t * m.t / m.w, vv = m.vv - m.v * m.v / m.w;
  return vt > 1e-9 && vv > 1e-9 ? cov / std::sqrt(vt * vv) : 0;
}

HeadingFit fit_heading(const DiscPixels& px, double radius) {
  HeadingFit fit;
  if (px.count < 16 || !(px.white - px.black > 0) || !(radius > 1)) return fit;
  // Coarse: every 15 degrees on every 4th to 8th pixel (at least ~40 of
  // them: every 8th from R ~ 13 px up). The pentagon covers about half the
  // disc, so the match peak is far wider than the step.
  constexpr int kCoarse = 24;
  static thread_local DiscPixels sub;
  subsample(px, std::clamp(static_cast<int>(px.count / 40), 4, 8), sub);
  double best = -1e9, best_a = 0;
  for (int k = 0; k < kCoarse; ++k) {
    const double a = 2 * M_PI * k / kCoarse;
    const double m = marker_match(sub, radius, a, -1);
    if (m > best) {
      best = m;
      best_a = a;
    }
  }
  // One wide parabolic step is enough here: refine_heading finishes the job.
  return parabolic_peak(px, radius, -1, best_a, 2 * M_PI / kCoarse / 2, 1, 1.0);
}

HeadingFit refine_heading(const DiscPixels& px, double radius, double heading, int id) {
  if (px.count < 16 || !(px.white - px.black > 0) || !(radius > 1) || id < 0 || id > 63)
    return HeadingFit{};
  // A wide, fixed spacing: when the model fits, the match is the image's
  // correlation with a rotated copy of itself, symmetric in the angle error
  // whatever its shape, so the point where f(a - h) = f(a + h) is the true
  // heading, and a wide h averages over the pixel-grid ripple that a narrow
  // parabola would chase.
  return parabolic_peak(px, radius, id, heading, 6.0 * M_PI / 180, 1, 1.0);
}

}  // namespace decode
}  // namespace mrt
