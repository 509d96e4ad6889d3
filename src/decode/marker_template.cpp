#include "decode/marker_template.hpp"

#include <algorithm>
#include <cmath>

#include "decode/marker_geometry.hpp"
#include "decode/simd_loops.hpp"

namespace mrt {
namespace decode {

namespace {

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

template <bool full>
MRT_SIMD_CLONES void darkness_pass(const float* __restrict dxs, const float* __restrict dys, int n,
                                   const DarknessLoop& L, float weight, float* __restrict dark,
                                   float* __restrict use) {
  const float fc = L.fc, fs = L.fs, sx = L.shift_x, sy = L.shift_y;
  const float psx = L.psx, psy = L.psy, psoff = L.psoff, phy = L.phy, hc = L.half_cell;
  const float cu0 = L.cu[0], cu1 = L.cu[1], cu2 = L.cu[2], cw0 = L.cw[0], cw1 = L.cw[1];
  const float m0 = L.cell[0], m1 = L.cell[1], m2 = L.cell[2], m3 = L.cell[3], m4 = L.cell[4], m5 = L.cell[5];
  const float mx0 = L.mx0, mx1 = L.mx1, my = L.my;
  for (int i = 0; i < n; ++i) {
    const float dx = dxs[i] - sx, dy = dys[i] - sy;
    const float u = dx * fc + dy * fs, w = dy * fc - dx * fs;
    const float aw = vabs(w);
    const float sd = vmax(vmax(-u, aw - phy), u * psx + aw * psy - psoff);
    float d = vclamp01(0.5f - sd);
    if (full) {
      const float ru0 = vclamp01(hc - vabs(u - cu0)), ru1 = vclamp01(hc - vabs(u - cu1));
      const float ru2 = vclamp01(hc - vabs(u - cu2));
      const float rw0 = vclamp01(hc - vabs(w - cw0)), rw1 = vclamp01(hc - vabs(w - cw1));
      const float cells = rw0 * (ru0 * m0 + ru1 * m1 + ru2 * m2) + rw1 * (ru0 * m3 + ru1 * m4 + ru2 * m5);
      d = vmin(1.0f, d + cells);
      dark[i] += weight * d;
    } else {
      // The barcode's content is not known yet: don't care.
      const float in_block = static_cast<float>(u > mx0) * static_cast<float>(u < mx1) * static_cast<float>(aw < my);
      dark[i] += weight * d;
      use[i] *= 1.0f - in_block;
    }
  }
}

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

void marker_darkness(const DiscPixels& px, double radius, double heading, const MarkerInk& ink,
                     const TemplateBlur& blur, std::vector<float>& dark, std::vector<float>& use) {
  const size_t n = px.value.size();
  dark.assign(n, 0.0f);
  use.assign(px.weight.begin(), px.weight.end());
  if (n == 0 || !(radius > 0)) return;
  const float inv2s = static_cast<float>(1.0 / (2 * blur.soft_edge));
  DarknessLoop L;
  L.fc = static_cast<float>(std::cos(heading) * inv2s);
  L.fs = static_cast<float>(std::sin(heading) * inv2s);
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
  // The motion smear as the mean over evenly spaced positions of a box.
  const int k = std::max(1, blur.shifts);
  const float weight = 1.0f / static_cast<float>(k);
  for (int j = 0; j < k; ++j) {
    const double f = k == 1 ? 0.0 : static_cast<double>(j) / (k - 1) - 0.5;
    L.shift_x = static_cast<float>(f * blur.motion_x);
    L.shift_y = static_cast<float>(f * blur.motion_y);
    if (L.full)
      darkness_pass<true>(px.dx.data(), px.dy.data(), static_cast<int>(n), L, weight, dark.data(), use.data());
    else
      darkness_pass<false>(px.dx.data(), px.dy.data(), static_cast<int>(n), L, weight, dark.data(), use.data());
  }
}

}  // namespace decode
}  // namespace mrt
