#include "decode/heading_fit.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>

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

MatchSums accumulate(const DiscPixels& px, double radius, double heading, int id) {
  MatchSums out;
  const double span = px.white - px.black;
  if (px.count == 0 || !(span > 0) || !(radius > 0)) return out;
  constexpr int kV = marker::kPentagonVertices;
  const double c = std::cos(heading), s = std::sin(heading);
  // Marker-frame edge normals rotated into the image (n_img = Rot(heading) n),
  // pre-scaled so the ramp is a plain clamp.
  const float inv2s = 1.0f / (2 * kSoftEdge);
  static const struct Edges {
    double nx[kV], ny[kV], off[kV];
    Edges() {
      for (int i = 0; i < kV; ++i) marker::pentagon_edge(i, nx[i], ny[i], off[i]);
    }
  } edges;
  float nx[kV], ny[kV], off[kV];
  for (int i = 0; i < kV; ++i) {
    nx[i] = static_cast<float>((c * edges.nx[i] - s * edges.ny[i]) * inv2s);
    ny[i] = static_cast<float>((s * edges.nx[i] + c * edges.ny[i]) * inv2s);
    off[i] = static_cast<float>(edges.off[i] * radius * inv2s + 0.5);
  }
  const bool full = id >= 0;
  float cu[marker::kCells], cw[marker::kCells], cb[marker::kCells];
  for (int b = 0; b < marker::kCells; ++b) {
    cu[b] = static_cast<float>(marker::cell_centre_x(b) * radius);
    cw[b] = static_cast<float>(marker::cell_centre_y(b) * radius);
    cb[b] = full && ((id >> b) & 1) ? 1.0f : 0.0f;
  }
  const float half_cell = static_cast<float>(0.5 * marker::kCellSide * radius);
  const float fc = static_cast<float>(c), fs = static_cast<float>(s);
  const float mx0 = static_cast<float>((marker::kBarcodeX0 - 0.04) * radius);
  const float mx1 = static_cast<float>((marker::kBarcodeX1 + 0.04) * radius);
  const float my = static_cast<float>((marker::kBarcodeHalfY + 0.04) * radius);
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
  const V vinv_span = cv::v_setall_f32(inv_span), vinv2s = cv::v_setall_f32(inv2s);
  const V vhalf_cell = cv::v_setall_f32(half_cell);
  const V vmx0 = cv::v_setall_f32(mx0), vmx1 = cv::v_setall_f32(mx1), vmy = cv::v_setall_f32(my);
  V vsum = zero, vused = zero, vt = zero, vtt = zero, vv = zero, vvv = zero, vtv = zero;
  for (int i = 0; i < n; i += 4) {
    const V dx = cv::v_load(dxs + i), dy = cv::v_load(dys + i);
    V sd = dx * cv::v_setall_f32(nx[0]) + dy * cv::v_setall_f32(ny[0]) - cv::v_setall_f32(off[0]);
    for (int e = 1; e < kV; ++e)
      sd = cv::v_max(sd, dx * cv::v_setall_f32(nx[e]) + dy * cv::v_setall_f32(ny[e]) - cv::v_setall_f32(off[e]));
    V dark = cv::v_min(one, cv::v_max(zero, zero - sd));
    const V u = dx * vfc + dy * vfs, w = dy * vfc - dx * vfs;
    V weight = cv::v_load(ws + i);
    if (full) {
      V cells = zero;
      for (int b = 0; b < marker::kCells; ++b) {
        if (cb[b] == 0.0f) continue;
        const V ru = cv::v_min(one, cv::v_max(zero, half + (vhalf_cell - cv::v_abs(u - cv::v_setall_f32(cu[b]))) * vinv2s));
        const V rw = cv::v_min(one, cv::v_max(zero, half + (vhalf_cell - cv::v_abs(w - cv::v_setall_f32(cw[b]))) * vinv2s));
        cells = cells + ru * rw;
      }
      dark = cv::v_min(one, dark + cells);
    } else {
      // The barcode's content is not known yet: don't care.
      const V inside = (u > vmx0) & (u < vmx1) & (cv::v_abs(w) < vmy);
      weight = cv::v_select(inside, zero, weight);
    }
    const V seen = (vwhite - cv::v_load(vs + i)) * vinv_span - half;
    const V wd = weight * dark, ws_ = weight * seen;
    vsum = vsum + ws_ * (dark + dark - one);
    vused = vused + weight;
    vt = vt + wd;
    vtt = vtt + wd * dark;
    vv = vv + ws_;
    vvv = vvv + ws_ * seen;
    vtv = vtv + wd * seen;
  }
  out.match = cv::v_reduce_sum(vsum);
  out.w = cv::v_reduce_sum(vused);
  out.t = cv::v_reduce_sum(vt);
  out.tt = cv::v_reduce_sum(vtt);
  out.v = cv::v_reduce_sum(vv);
  out.vv = cv::v_reduce_sum(vvv);
  out.tv = cv::v_reduce_sum(vtv);
#else
  for (int i = 0; i < n; ++i) {
    const float dx = dxs[i], dy = dys[i];
    float sd = nx[0] * dx + ny[0] * dy - off[0];
    for (int e = 1; e < kV; ++e) sd = std::max(sd, nx[e] * dx + ny[e] * dy - off[e]);
    float dark = std::clamp(-sd, 0.0f, 1.0f);
    const float u = dx * fc + dy * fs, w = dy * fc - dx * fs;
    float weight = ws[i];
    if (full) {
      float cells = 0;
      for (int b = 0; b < marker::kCells; ++b) {
        const float ru = std::clamp(0.5f + (half_cell - std::abs(u - cu[b])) * inv2s, 0.0f, 1.0f);
        const float rw = std::clamp(0.5f + (half_cell - std::abs(w - cw[b])) * inv2s, 0.0f, 1.0f);
        cells += cb[b] * ru * rw;
      }
      dark = std::min(1.0f, dark + cells);
    } else if (u > mx0 && u < mx1 && std::abs(w) < my) {
      weight = 0;  // the barcode's content is not known yet: don't care
    }
    const double seen = (white - vs[i]) * inv_span - 0.5f;
    out.match += weight * (2 * dark - 1) * seen;
    out.w += weight;
    out.t += weight * dark;
    out.tt += weight * dark * dark;
    out.v += weight * seen;
    out.vv += weight * seen * seen;
    out.tv += weight * dark * seen;
  }
#endif
  return out;
}

}  // namespace

double marker_match(const DiscPixels& px, double radius, double heading, int id) {
  const MatchSums m = accumulate(px, radius, heading, id);
  // seen - 1/2 is +-0.5 on clean black / white: a perfect match scores ~1.
  return m.w > 0 ? 2.0 * m.match / m.w : 0;
}

double marker_correlation(const DiscPixels& px, double radius, double heading, int id) {
  if (id < 0 || id > 63) return 0;
  const MatchSums m = accumulate(px, radius, heading, id);
  if (!(m.w > 0)) return 0;
  const double cov = m.tv - m.t * m.v / m.w, vt = m.tt - m.t * m.t / m.w, vv = m.vv - m.v * m.v / m.w;
  return vt > 1e-9 && vv > 1e-9 ? cov / std::sqrt(vt * vv) : 0;
}

HeadingFit fit_heading(const DiscPixels& px, double radius) {
  HeadingFit fit;
  if (px.count < 16 || !(px.white - px.black > 0) || !(radius > 1)) return fit;
  // Coarse: every 15 degrees on a quarter of the pixels. The pentagon covers
  // about half the disc, so the match peak is far wider than the step.
  constexpr int kCoarse = 24;
  static thread_local DiscPixels sub;
  subsample(px, 4, sub);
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
  return parabolic_peak(px, radius, id, heading, 6.0 * M_PI / 180, 2, 1.0);
}

}  // namespace decode
}  // namespace mrt
