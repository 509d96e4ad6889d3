#include "decode/occluder_mask.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "decode/marker_geometry.hpp"
#include "decode/simd_loops.hpp"

namespace mrt {
namespace decode {

namespace {

// The pentagon's slanted edge with |w|: n . (u, |w|) - off, > 0 outside.
struct SlantedEdge {
  double nx, ny, off;
  SlantedEdge() {
    marker::pentagon_edge(0, nx, ny, off);
    ny = std::abs(ny);
  }
};
const SlantedEdge kSlant;

// Which pixels are dark where the marker is white (bit 0) and bright where
// it is black (bit 1), in one vectorised pass.
struct RegionTest {
  float c, s;                 // heading
  float margin, rim2;         // edge margin, px; rim radius squared
  float sx, sy, soff, phy;    // pentagon: slanted edge (|w|), top/bottom edge
  float bx0, bx1, by;         // barcode block
  float dark_level, bright_level;
};

MRT_SIMD_CLONES void test_regions(const float* __restrict dxs, const float* __restrict dys,
                                  const float* __restrict vs, const float* __restrict ws,
                                  const float* __restrict tops, int n, const RegionTest& t,
                                  float* __restrict flags) {
  const RegionTest T = t;
  for (int i = 0; i < n; ++i) {
    const float dx = dxs[i], dy = dys[i];
    const float u = dx * T.c + dy * T.s, w = dy * T.c - dx * T.s;
    const float aw = vabs(w);
    // The pentagon's signed distance (its three terms, as marker_template's).
    const float pd = vmax(vmax(-u, aw - T.phy), u * T.sx + aw * T.sy - T.soff);
    const float bd = vmax(vmax(T.bx0 - u, u - T.bx1), aw - T.by);
    const float live = static_cast<float>(ws[i] > 0);
    const float white_region = static_cast<float>(pd >= T.margin) * static_cast<float>(bd >= T.margin) *
                               static_cast<float>(dx * dx + dy * dy <= T.rim2);
    const float dark = white_region * static_cast<float>(vs[i] < T.dark_level);
    const float bright = static_cast<float>(pd < -T.margin) * static_cast<float>(vs[i] > T.bright_level) *
                         (1.0f - tops[i]);
    flags[i] = live * (dark + 2.0f * bright);
  }
}

}  // namespace

OccluderMask mask_occluders(DiscPixels& px, double radius, double heading, double blur_px,
                            const std::vector<cv::Point2d>& ring_gaps) {
  OccluderMask out;
  const double span = px.white - px.black;
  if (px.count < 24 || !(span > 10) || !(radius > 1)) return out;
  // Margins keep the blurred edges of the marker's own parts out.
  const double margin = 0.5 + 1.2 * blur_px;
  const double rim = marker::kRingInner * radius - margin;
  RegionTest t;
  t.c = static_cast<float>(std::cos(heading));
  t.s = static_cast<float>(std::sin(heading));
  t.margin = static_cast<float>(margin);
  t.rim2 = static_cast<float>(rim * rim);
  t.sx = static_cast<float>(kSlant.nx);
  t.sy = static_cast<float>(kSlant.ny);
  t.soff = static_cast<float>(kSlant.off * radius);
  t.phy = static_cast<float>(marker::kPentagon[1][1] * radius);
  t.bx0 = static_cast<float>(marker::kBarcodeX0 * radius);
  t.bx1 = static_cast<float>(marker::kBarcodeX1 * radius);
  t.by = static_cast<float>(marker::kBarcodeHalfY * radius);
  t.dark_level = static_cast<float>(px.black + 0.45 * span);
  t.bright_level = static_cast<float>(px.black + 0.55 * span);
  static thread_local std::vector<float> flags;
  flags.resize(px.value.size());
  test_regions(px.dx.data(), px.dy.data(), px.value.data(), px.weight.data(), px.at_top.data(),
               static_cast<int>(px.count), t, flags.data());
  static thread_local std::vector<int> dark, bright;
  dark.clear();
  bright.clear();
  for (size_t i = 0; i < px.count; ++i) {
    if (flags[i] == 0) continue;
    (flags[i] >= 2 ? bright : dark).push_back(static_cast<int>(i));
  }
  // Glints saturate (they are left out as clipped elsewhere); what is
  // bright in the pentagon's core and not clipped goes.
  out.bright = static_cast<int>(bright.size());
  for (int i : bright) {
    px.weight[i] = 0;
    ++out.masked;
  }
  out.dark = static_cast<int>(dark.size());
  // Dark pixels and ring gaps together: a cable shows in both, and a cable
  // along the barcode block shows mostly in the gaps.
  static thread_local std::vector<cv::Point2d> pts;
  pts.clear();
  for (int i : dark) pts.emplace_back(px.dx[i], px.dy[i]);
  for (const cv::Point2d& g : ring_gaps) pts.push_back(g);
  if (pts.size() < 3) return out;
  // The points' principal axis: a cable when they spread along it and
  // hardly across.
  double mx = 0, my = 0;
  for (const cv::Point2d& p : pts) {
    mx += p.x;
    my += p.y;
  }
  mx /= pts.size();
  my /= pts.size();
  double sxx = 0, sxy = 0, syy = 0;
  for (const cv::Point2d& p : pts) {
    const double ex = p.x - mx, ey = p.y - my;
    sxx += ex * ex;
    sxy += ex * ey;
    syy += ey * ey;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // major axis
  const double nx = -std::sin(angle), ny = std::cos(angle);    // its normal
  const double offset = nx * mx + ny * my;
  double across = 0, along_lo = 1e9, along_hi = -1e9;
  for (const cv::Point2d& p : pts) {
    across = std::max(across, std::abs(nx * p.x + ny * p.y - offset));
    const double t = ny * p.x - nx * p.y;
    along_lo = std::min(along_lo, t);
    along_hi = std::max(along_hi, t);
  }
  // A line: long (over half of R) and thin (0.15 R either side, blur and
  // pixels aside), with dark pixels inside: ring gaps alone are also what
  // motion blur leaves along the direction of travel, or a neighbour.
  out.line = out.dark >= 3 && pts.size() >= 4 && along_hi - along_lo > 0.5 * radius &&
             across < 0.15 * radius + margin;
  if (!out.line) {
    for (int i : dark) {
      px.weight[i] = 0;
      ++out.masked;
    }
    return out;
  }
  out.line_nx = nx;
  out.line_ny = ny;
  out.line_offset = offset;
  out.half_width = across + margin;
  for (size_t i = 0; i < px.count; ++i) {
    if (px.weight[i] <= 0) continue;
    if (std::abs(nx * px.dx[i] + ny * px.dy[i] - offset) <= out.half_width) {
      px.weight[i] = 0;
      ++out.masked;
    }
  }
  return out;
}

int mask_glints(DiscPixels& px, const cv::Mat& raw, double halo) {
  if (px.clipped == 0 || px.white_clips || raw.empty()) return 0;
  // The clipped pixels' halo, on the crop.
  static thread_local cv::Mat near;
  near.create(raw.size(), CV_8UC1);
  near.setTo(0);
  const int reach = static_cast<int>(std::ceil(halo));
  const double halo2 = halo * halo;
  for (size_t i = 0; i < px.count; ++i) {
    // (A site dropped for clipping broadly is a channel's gain, no glint.)
    if (px.at_top[i] == 0 || px.weight[i] <= 0) continue;
    const int x = px.crop_index[i] % raw.cols, y = px.crop_index[i] / raw.cols;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= raw.cols || yy >= raw.rows || dx * dx + dy * dy > halo2) continue;
        near.at<uint8_t>(yy, xx) = 1;
      }
  }
  int masked = 0;
  for (size_t i = 0; i < px.count; ++i) {
    if (px.weight[i] <= 0 || !near.data[px.crop_index[i]]) continue;
    px.weight[i] = 0;
    ++masked;
  }
  return masked;
}

}  // namespace decode
}  // namespace mrt
