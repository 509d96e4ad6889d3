#include "decode/ring_locator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "decode/marker_geometry.hpp"
#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

// The printed ring's mid-line, in R: half-peak crossings of a ring blurred
// by any symmetric blur lie symmetric about it.
constexpr double kRingMid = 0.5 * (marker::kRingInner + marker::kRingOuter);

// Measured on rendered rings of R = 9..26 px, blur 0..2.5 px.
constexpr double kRingMidBiasPx = 0.06;

// Narrow passes sample 0.6 .. 1.45 of the radius they expect: from any
// start within 0.2 R they begin inside the white disc and end beyond the
// ring's outer edge even when blur widens it, or the ring is up to 12 %
// larger than expected.
constexpr double kNarrowFirst = 0.6, kNarrowLast = 1.45;
// A fit further than this from the pass's start (in R) asks for the wide
// search; a size off the expectation by more than this asks for a pass at
// the size found.
constexpr double kStartTolerance = 0.2, kSizeTolerance = 0.12;

struct Pass {
  RayScan scan;
  EdgeFitResult fit;
  double radius = 0;  // R the pass was cast for
};

Pass cast_and_fit(const Image& ringness, const Rect& inside, const RaySpan& span, double radius, int rounds) {
  Pass p;
  p.radius = radius;
  cast_rays(ringness, inside, span, p.scan);
  p.fit = fit_ring_edges(p.scan.points, radius, span.origin_x, span.origin_y, rounds);
  return p;
}

Pass narrow_pass(const Image& ringness, const Rect& inside, double radius, double ox, double oy) {
  RaySpan span;
  span.origin_x = ox;
  span.origin_y = oy;
  span.r_first = kNarrowFirst * radius;
  span.r_last = kNarrowLast * radius;
  span.step = 0.5;
  span.max_run_width = 0.9 * radius;
  return cast_and_fit(ringness, inside, span, radius, 5);
}

// The first narrow pass from the detector's centre reads only the pixels
// of near_ring_box (clipped to the valid ones): its rays end inside it.
// decode_pose asks for it twice when the ring needs the wide search, once
// on the ringness of that box and once on the whole crop's, which holds
// the same values there: the second ask is answered from the first's
// pass, kept with the pixels it read and checked against them.
class FirstPassMemo {
 public:
  // The pass kept for (cx, cy, nominal) on `read`, if those pixels of
  // `ringness` are still the ones it read; forgotten either way.
  bool take(const Image& ringness, const Rect& read, double cx, double cy, double nominal, Pass& out) {
    if (!held_) return false;
    held_ = false;
    if (cx != cx_ || cy != cy_ || nominal != nominal_ || read != read_ || !same_pixels(ringness)) return false;
    out = std::move(pass_);
    return true;
  }

  void keep(const Image& ringness, const Rect& read, double cx, double cy, double nominal, Pass&& pass) {
    held_ = true;
    cx_ = cx;
    cy_ = cy;
    nominal_ = nominal;
    read_ = read;
    pixels_.resize(static_cast<size_t>(read.area()));
    for (int y = 0; y < read.height; ++y)
      std::memcpy(&pixels_[static_cast<size_t>(y) * read.width], ringness.ptr<uint32_t>(read.y + y) + read.x,
                  sizeof(uint32_t) * read.width);
    pass_ = std::move(pass);
  }

 private:
  bool same_pixels(const Image& ringness) const {
    for (int y = 0; y < read_.height; ++y)
      if (std::memcmp(&pixels_[static_cast<size_t>(y) * read_.width], ringness.ptr<uint32_t>(read_.y + y) + read_.x,
                      sizeof(uint32_t) * read_.width) != 0)
        return false;
    return true;
  }

  bool held_ = false;
  double cx_ = 0, cy_ = 0, nominal_ = 0;
  Rect read_;
  std::vector<uint32_t> pixels_;
  Pass pass_;
};

FirstPassMemo& first_pass_memo() { return thread_buffers<FirstPassMemo>(); }

// The ringness of the pixels within r of a centre: its sum and their
// number (integers: the sum is exact in any order).
struct DiscRingness {
  int sum = 0, pixels = 0;
};

// Columns [x0, x1] of one row, dy2 the row's squared distance from the
// centre. Branch-free (the circle test would mispredict at every run end)
// and vectorised.
MRT_SIMD_CLONES void disc_row_ringness(const uint32_t* __restrict row, int x0, int x1, double cx, double dy2,
                                       double r2, DiscRingness& out) {
  int sum = 0, pixels = 0;
#pragma omp simd reduction(+ : sum, pixels)
  for (int x = x0; x <= x1; ++x) {
    const double dx = x - cx;
    const int in = dx * dx + dy2 <= r2 ? 1 : 0;
    sum += static_cast<int>(row[x] & 0xFF) & -in;  // the pixel's own ringness: the low byte
    pixels += in;
  }
  out.sum += sum;
  out.pixels += pixels;
}

DiscRingness disc_ringness(const Image& ringness, const Rect& inside, double cx, double cy, double r) {
  DiscRingness out;
  const int x0 = std::max(inside.x, static_cast<int>(cx - r));
  const int x1 = std::min(inside.x + inside.width - 1, static_cast<int>(cx + r) + 1);
  const int y0 = std::max(inside.y, static_cast<int>(cy - r));
  const int y1 = std::min(inside.y + inside.height - 1, static_cast<int>(cy + r) + 1);
  for (int y = y0; y <= y1; ++y)
    disc_row_ringness(ringness.ptr<uint32_t>(y), x0, x1, cx, (y - cy) * (y - cy), r * r, out);
  return out;
}

// R of a fitted pass: the edges' mean radius against the printed mid-line
// (only the inner edge: against the inner radius).
double fitted_radius(const RingEllipses& e) {
  if (e.has[0] && e.has[1]) return 0.5 * (e.radius[0] + e.radius[1]) / kRingMid;
  if (e.has[0]) return e.radius[0] / marker::kRingInner;
  return 0;
}

}  // namespace

Rect near_ring_box(double cx, double cy, const RadiusRange& radii) {
  // The first narrow pass reaches kNarrowLast R from the start, and
  // bilinear sampling one pixel beyond.
  const double reach = kNarrowLast * radii.nominal + 2;
  const int x0 = static_cast<int>(std::floor(cx - reach)), y0 = static_cast<int>(std::floor(cy - reach));
  const int x1 = static_cast<int>(std::ceil(cx + reach)), y1 = static_cast<int>(std::ceil(cy + reach));
  return Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

RingFit fit_ring(const Image& ringness, const Rect& valid, const RadiusRange& radii, double cx, double cy,
                 bool wide_search) {
  RingFit fit;
  fit.rays_total = kRingRays;
  if (ringness.empty() || ringness.type() != kQuad8 || !(radii.nominal > 1) || !std::isfinite(cx) ||
      !std::isfinite(cy))
    return fit;
  const Rect inside = valid & Rect(0, 0, ringness.cols, ringness.rows);
  if (inside.width < 4 || inside.height < 4) return fit;
  const double r_lo = std::max(1.0, std::min(radii.min, radii.nominal));
  const double r_hi = std::max(radii.max, radii.nominal);

  // The detector's centre is usually within a pixel or two: one narrow
  // pass at the nominal size mostly suffices.
  const Rect first_read = inside & near_ring_box(cx, cy, radii);
  Pass pass;
  if (!first_pass_memo().take(ringness, first_read, cx, cy, radii.nominal, pass))
    pass = narrow_pass(ringness, inside, radii.nominal, cx, cy);
  const RingEllipses* e = &pass.fit.ellipses;
  const bool near_start =
      e->ok && std::hypot(e->cx - cx, e->cy - cy) < kStartTolerance * radii.nominal;
  const bool same_size = std::abs(fitted_radius(*e) - radii.nominal) < kSizeTolerance * radii.nominal;
  if (!(near_start && same_size) && !wide_search) {
    fit.needs_wide = true;
    first_pass_memo().keep(ringness, first_read, cx, cy, radii.nominal, std::move(pass));
    return fit;
  }
  if (!near_start) {
    // Wide first pass over the whole radius range: the coarse centre may be
    // ~0.4 R off.
    RaySpan span;
    span.origin_x = cx;
    span.origin_y = cy;
    span.r_first = 0.3 * r_lo;
    span.r_last = 1.8 * r_hi;
    span.step = 0.8;
    span.ray_step = 2;
    span.max_run_width = 0.55 * r_hi;
    pass = cast_and_fit(ringness, inside, span, radii.nominal, 3);
    if (!pass.fit.ellipses.ok) return fit;
  }
  // Narrow passes from the fitted centre at the fitted size: rays now cross
  // the ring at right angles and see less of any neighbour. A start a pixel
  // off tilts them by under 5 degrees at R >= 13, so only larger shifts (or
  // another size) earn a new pass.
  const bool settled = near_start && same_size;
  for (int it = settled ? 1 : 0; it < 3; ++it) {
    const RingEllipses& cur = pass.fit.ellipses;
    const double found = fitted_radius(cur);
    const double expect = std::clamp(found > 0 ? found : pass.radius, 0.9 * r_lo, 1.1 * r_hi);
    const double redo = std::max(0.3, 0.07 * expect);
    const bool moved = std::hypot(cur.cx - pass.scan.origin_x, cur.cy - pass.scan.origin_y) >= redo;
    const bool resized = std::abs(expect - pass.radius) >= kSizeTolerance * pass.radius;
    if (it > 0 && !moved && !resized) break;
    if (std::hypot(cur.cx - cx, cur.cy - cy) > 1.2 * r_hi) return fit;
    Pass next = narrow_pass(ringness, inside, expect, cur.cx, cur.cy);
    if (!next.fit.ellipses.ok) return fit;
    pass = std::move(next);
  }

  const RingEllipses& c = pass.fit.ellipses;
  fit.ellipses = c;
  fit.r_inner = c.has[0] ? c.radius[0] : 0;
  fit.r_outer = c.has[1] ? c.radius[1] : 0;
  fit.radius = fitted_radius(c);
  fit.level = pass.scan.level;
  fit.rays_visible = pass.scan.visible;
  fit.residual = pass.fit.residual_rms;
  bool good[kRingRays] = {};
  for (const RingEdgePoint& p : pass.scan.points)
    if (p.inlier && p.kind == EdgeKind::Inner) good[p.ray] = true;
  fit.rays_good = static_cast<int>(std::count(good, good + kRingRays, true));
  if (pass.scan.rays == kRingRays)
    for (int k = 0; k < kRingRays; ++k)
      if (pass.scan.complete[k] && !good[k]) fit.broken_rays |= uint64_t(1) << k;
  // The ring's shape: the harmonics both edges share, relative to their
  // radii (what blur adds to one edge it takes from the other).
  double e_c = 0, e_s = 0;
  if (c.has[0] && c.has[1]) {
    e_c = (c.cos2[0] + c.cos2[1]) / (c.radius[0] + c.radius[1]);
    e_s = (c.sin2[0] + c.sin2[1]) / (c.radius[0] + c.radius[1]);
  } else if (c.has[0] && c.radius[0] > 0) {
    e_c = c.cos2[0] / c.radius[0];
    e_s = c.sin2[0] / c.radius[0];
  }
  fit.blur = estimate_blur(pass.scan, c, fit.radius);
  // Blurring a ring of radius r by s pulls its half-peak mid-line in by
  // about s^2 / 2r (the disc's side holds less of the blurred ring than the
  // floor's side gives up), and the crossings found on the sampled rays sit
  // kRingMidBiasPx outside it: both put back.
  if (fit.blur.ok && c.has[0] && c.has[1]) {
    const double mid = 0.5 * (c.radius[0] + c.radius[1]);
    fit.radius = (mid + fit.blur.ring_sigma * fit.blur.ring_sigma / (2 * mid) - kRingMidBiasPx) / kRingMid;
  }
  fit.frame = MarkerFrame::from_ellipse(c.cx, c.cy, fit.radius, e_c, e_s);

  // Ringness well inside the disc: ~0 for a marker, high for a solid red disc.
  const double r_in = 0.6 * fit.radius * std::min(1.0, fit.frame.axis_ratio);
  const DiscRingness disc = disc_ringness(ringness, inside, c.cx, c.cy, r_in);
  fit.interior = disc.pixels && fit.level > 0 ? static_cast<double>(disc.sum) / disc.pixels / fit.level : 1;
  fit.ok = c.has[0] && fit.rays_good >= 3 && fit.radius > 0;
  return fit;
}

}  // namespace decode
}  // namespace mrt
