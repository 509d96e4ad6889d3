#include "decode/marker_template.hpp"

#include <algorithm>
#include <cmath>

#include "decode/marker_geometry.hpp"
#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

const marker::PentagonTerms<double> kPent;

// Everything one pass of the darkness loop needs, pre-scaled so that each
// ramp is a plain clamp: distances are in units of twice the soft edge.
struct DarknessLoop {
  float fc, fs;               // rotation by the heading, scaled
  float shift_x, shift_y;     // this pass's motion offset, px
  float psx, psy, psoff, phy; // pentagon terms, scaled
  float half_cell;            // cell half-side, scaled, + 0.5
  float cu[3], cw[2];         // cell centres, scaled
  float cell[6];              // the cells' darkness
  float mx0, mx1, my;         // barcode block (pentagon-only model: not used)
  bool full;
};

// The model darkness of one pixel at (dx, dy) (px, marker frame), and
// whether it is used.
template <bool full>
inline float pixel_darkness(float dx, float dy, const DarknessLoop& L, float& used) {
  const float u = dx * L.fc + dy * L.fs, w = dy * L.fc - dx * L.fs;
  const float aw = vabs(w);
  const float sd = vmax(vmax(-u, aw - L.phy), u * L.psx + aw * L.psy - L.psoff);
  float d = vclamp01(0.5f - sd);
  if (full) {
    const float hc = L.half_cell;
    const float ru0 = vclamp01(hc - vabs(u - L.cu[0])), ru1 = vclamp01(hc - vabs(u - L.cu[1]));
    const float ru2 = vclamp01(hc - vabs(u - L.cu[2]));
    const float rw0 = vclamp01(hc - vabs(w - L.cw[0])), rw1 = vclamp01(hc - vabs(w - L.cw[1]));
    const float cells = rw0 * (ru0 * L.cell[0] + ru1 * L.cell[1] + ru2 * L.cell[2]) +
                        rw1 * (ru0 * L.cell[3] + ru1 * L.cell[4] + ru2 * L.cell[5]);
    d = vmin(1.0f, d + cells);
    used = 1.0f;
  } else {
    // The barcode's content is not known yet: don't care.
    used = 1.0f - static_cast<float>(u > L.mx0) * static_cast<float>(u < L.mx1) * static_cast<float>(aw < L.my);
  }
  return d;
}

// The sums with the darkness computed on the fly: the common case of no
// motion smear.
// (`stats`: also the sums a correlation needs; a heading search needs
// only w and match.)
template <bool full, bool stats>
MRT_SIMD_CLONES TemplateSums direct_sums(const float* __restrict dxs, const float* __restrict dys,
                                         const float* __restrict vs, const float* __restrict ws, int n,
                                         const DarknessLoop& loop, float white, float inv_span) {
  const DarknessLoop L = loop;  // a local copy: nothing the loop stores can alias it
  float w = 0, match = 0, st = 0, stt = 0, ss_ = 0, sss = 0, sts = 0;
#pragma omp simd reduction(+ : w, match, st, stt, ss_, sss, sts)
  for (int i = 0; i < n; ++i) {
    float used;
    const float t = pixel_darkness<full>(dxs[i], dys[i], L, used);
    const float u = ws[i] * used;
    const float s = (white - vs[i]) * inv_span - 0.5f;
    w += u;
    match += u * (2 * t - 1) * s;
    if (stats) {
      st += u * t;
      stt += u * t * t;
      ss_ += u * s;
      sss += u * s * s;
      sts += u * t * s;
    }
  }
  return {w, match, st, stt, ss_, sss, sts};
}

// One motion position's darkness, added (times `weight`) into dark; use
// collects the "used" factor.
template <bool full>
MRT_SIMD_CLONES void darkness_pass(const float* __restrict dxs, const float* __restrict dys, int n,
                                   const DarknessLoop& loop, float weight, float* __restrict dark,
                                   float* __restrict use) {
  const DarknessLoop L = loop;
  for (int i = 0; i < n; ++i) {
    float used;
    dark[i] += weight * pixel_darkness<full>(dxs[i] - L.shift_x, dys[i] - L.shift_y, L, used);
    use[i] *= used;
  }
}

MRT_SIMD_CLONES TemplateSums sums_of(const float* __restrict dark, const float* __restrict use,
                                     const float* __restrict vs, int n, float white, float inv_span) {
  float w = 0, match = 0, st = 0, stt = 0, ss_ = 0, sss = 0, sts = 0;
#pragma omp simd reduction(+ : w, match, st, stt, ss_, sss, sts)
  for (int i = 0; i < n; ++i) {
    const float t = dark[i], u = use[i];
    const float s = (white - vs[i]) * inv_span - 0.5f;
    w += u;
    match += u * (2 * t - 1) * s;
    st += u * t;
    stt += u * t * t;
    ss_ += u * s;
    sss += u * s * s;
    sts += u * t * s;
  }
  return {w, match, st, stt, ss_, sss, sts};
}

// The motion smear's per-pixel darkness and use, for template_sums.
struct MotionBuffers {
  std::vector<float> dark, use;
};

}  // namespace

TemplateBlur template_blur(const BlurEstimate& blur, const MarkerFrame& frame) {
  TemplateBlur t;
  // The template's edges stay sharp whatever the blur: a sharper template
  // than the image pins the heading better (blur 2 px: 1.9 against 2.6 deg
  // RMS with edges as soft as the blur). The soft edge keeps the match
  // smooth in the heading. Motion is modelled: it moves edges.
  t.soft_edge = 0.8;
  if (blur.motion > 1.5) {
    const double mx = blur.motion * blur.motion_dx, my = blur.motion * blur.motion_dy;
    t.motion_x = frame.m00 * mx + frame.m01 * my;
    t.motion_y = frame.m01 * mx + frame.m11 * my;
    t.shifts = std::clamp(static_cast<int>(std::ceil(blur.motion / 1.5)) + 1, 2, 7);
  }
  return t;
}

TemplateSums template_sums(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                           const TemplateBlur& blur, bool stats) {
  return template_sums(px, radius, std::cos(heading), std::sin(heading), ink, blur, stats);
}

TemplateSums template_sums(const DiscPixels& px, double radius, double cos_heading, double sin_heading,
                           const MarkerInk& ink, const TemplateBlur& blur, bool stats) {
  TemplateSums out;
  template_sums(px, radius, &cos_heading, &sin_heading, 1, ink, blur, stats, &out);
  return out;
}

void template_sums(const DiscPixels& px, double radius, const double* cos_headings, const double* sin_headings,
                   int headings, const MarkerInk& ink, const TemplateBlur& blur, bool stats, TemplateSums* out) {
  const size_t n = px.value.size();
  const double span = px.white - px.black;
  if (n == 0 || !(radius > 0) || !(span > 0)) {
    std::fill(out, out + std::max(headings, 0), TemplateSums{});
    return;
  }
  // Everything but the rotation once for all headings.
  const float inv2s = static_cast<float>(1.0 / (2 * blur.soft_edge));
  DarknessLoop L;
  L.shift_x = L.shift_y = 0;
  L.psx = static_cast<float>(kPent.sx);
  L.psy = static_cast<float>(kPent.sy);
  L.psoff = static_cast<float>(kPent.soff * radius * inv2s);
  L.phy = static_cast<float>(kPent.half_y * radius * inv2s);
  L.half_cell = static_cast<float>(0.5 * marker::kCellSide * radius * inv2s) + 0.5f;
  for (int col = 0; col < 3; ++col) L.cu[col] = static_cast<float>(marker::cell_centre_x(col) * radius * inv2s);
  for (int row = 0; row < 2; ++row) L.cw[row] = static_cast<float>(marker::cell_centre_y(3 * row) * radius * inv2s);
  L.full = ink.known;
  for (int b = 0; b < marker::kCells; ++b) L.cell[b] = ink.known ? ink.cell[b] : 0.0f;
  L.mx0 = static_cast<float>((marker::kBarcodeX0 - 0.04) * radius * inv2s);
  L.mx1 = static_cast<float>((marker::kBarcodeX1 + 0.04) * radius * inv2s);
  L.my = static_cast<float>((marker::kBarcodeHalfY + 0.04) * radius * inv2s);
  const float white = static_cast<float>(px.white), inv_span = static_cast<float>(1.0 / span);
  const int count = static_cast<int>(n);
  const int k = std::max(1, blur.shifts);
  const float *dx = px.dx.data(), *dy = px.dy.data(), *v = px.value.data(), *w = px.weight.data();
  for (int h = 0; h < headings; ++h) {
    L.fc = static_cast<float>(cos_headings[h] * inv2s);
    L.fs = static_cast<float>(sin_headings[h] * inv2s);
    if (k == 1) {
      if (L.full)
        out[h] = stats ? direct_sums<true, true>(dx, dy, v, w, count, L, white, inv_span)
                       : direct_sums<true, false>(dx, dy, v, w, count, L, white, inv_span);
      else
        out[h] = stats ? direct_sums<false, true>(dx, dy, v, w, count, L, white, inv_span)
                       : direct_sums<false, false>(dx, dy, v, w, count, L, white, inv_span);
      continue;
    }
    // The motion smear as the mean over evenly spaced positions of a box.
    MotionBuffers& buffers = thread_buffers<MotionBuffers>();
    std::vector<float>& dark = buffers.dark;
    std::vector<float>& use = buffers.use;
    dark.assign(n, 0.0f);
    use.assign(px.weight.begin(), px.weight.end());
    const float weight = 1.0f / static_cast<float>(k);
    for (int j = 0; j < k; ++j) {
      const double f = static_cast<double>(j) / (k - 1) - 0.5;
      L.shift_x = static_cast<float>(f * blur.motion_x);  // px, as the pixels' offsets
      L.shift_y = static_cast<float>(f * blur.motion_y);
      if (L.full)
        darkness_pass<true>(dx, dy, count, L, weight, dark.data(), use.data());
      else
        darkness_pass<false>(dx, dy, count, L, weight, dark.data(), use.data());
    }
    L.shift_x = L.shift_y = 0;
    out[h] = sums_of(dark.data(), use.data(), v, count, white, inv_span);
  }
}

}  // namespace decode
}  // namespace mrt
