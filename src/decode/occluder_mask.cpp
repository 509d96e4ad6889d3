#include "decode/occluder_mask.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "decode/marker_geometry.hpp"
#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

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

// A cable across the ring breaks it twice, on opposite sides of its
// chord: the ring's gaps in two runs give the cable's line through their
// middles, whatever the disc shows (a cable over the pentagon hides where
// the white is). Runs of gaps closer than this (radians) are one run.
constexpr double kGapRunJoin = 3 * 2 * M_PI / 64;
// Each crossing breaks at least this many rays (one alone is noise).
constexpr int kMinGapRun = 2;
// A chord within asin(kMotionAlongSin) of a smear of kMotionGapsPx or more
// is the smear's.
constexpr double kMotionGapsPx = 2.0, kMotionAlongSin = 0.35;

struct Chord {
  bool ok = false;
  double nx = 0, ny = 0, offset = 0;  // n . (dx, dy) = offset
  double half_width = 0;              // the wider run's half chord, px
};

Chord chord_from_gaps(const std::vector<Point2d>& gaps, const Point2d& motion) {
  Chord c;
  if (gaps.size() < 2) return c;
  std::vector<double> angle;
  angle.reserve(gaps.size());
  for (const Point2d& g : gaps) angle.push_back(std::atan2(g.y, g.x));
  std::sort(angle.begin(), angle.end());
  // Runs of neighbouring angles, around the circle: start after the widest
  // step between them.
  const size_t n = angle.size();
  size_t start = 0;
  double widest = -1;
  for (size_t i = 0; i < n; ++i) {
    const double step = std::remainder(angle[(i + 1) % n] - angle[i], 2 * M_PI);
    const double wrapped = step < 0 ? step + 2 * M_PI : (n == 1 ? 2 * M_PI : step);
    if (wrapped > widest) {
      widest = wrapped;
      start = (i + 1) % n;
    }
  }
  struct Run {
    double first, last;
    int count;
  };
  std::vector<Run> runs;
  for (size_t k = 0; k < n; ++k) {
    const double a = angle[(start + k) % n];
    if (!runs.empty()) {
      double step = a - runs.back().last;
      if (step < 0) step += 2 * M_PI;
      if (step <= kGapRunJoin) {
        runs.back().last = a;
        ++runs.back().count;
        continue;
      }
    }
    runs.push_back({a, a, 1});
  }
  if (runs.size() < 2) return c;
  // More runs: the cable's are the two longest (a neighbour or smear adds
  // short ones).
  std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.count > b.count; });
  if (runs.size() > 2 && runs[2].count == runs[1].count) return c;
  runs.resize(2);
  if (runs[1].count < kMinGapRun) return c;
  const double r = std::hypot(gaps[0].x, gaps[0].y);
  Point2d mid[2];
  double half = 0;
  for (int k = 0; k < 2; ++k) {
    double extent = runs[k].last - runs[k].first;
    if (extent < 0) extent += 2 * M_PI;
    const double centre = runs[k].first + 0.5 * extent;
    mid[k] = Point2d(r * std::cos(centre), r * std::sin(centre));
    // One ray's spacing wider than the rays that missed the ring.
    half = std::max(half, 0.5 * r * (extent + 2 * M_PI / 64));
  }
  const Point2d d = mid[1] - mid[0];
  const double len = std::hypot(d.x, d.y);
  // A chord shorter than the radius cuts the ring's edge only, not the disc.
  if (len < r) return c;
  // Motion smears the ring thin where it runs along the travel: gaps at
  // both ends of the motion, which no cable made.
  const double smear = std::hypot(motion.x, motion.y);
  if (smear >= kMotionGapsPx && std::abs(d.x * motion.y - d.y * motion.x) < kMotionAlongSin * len * smear) return c;
  c.nx = -d.y / len;
  c.ny = d.x / len;
  c.offset = c.nx * mid[0].x + c.ny * mid[0].y;
  c.half_width = half;
  c.ok = true;
  return c;
}

// Of the chord's pixels, at least this share must be dark (cable or the
// marker's own black) for the chord to be taken as a cable.
constexpr double kChordDarkShare = 0.75;
// The chord's core tested: this share of its half width.
constexpr double kChordCoreShare = 0.5;

// mask_glints' map of the clipped pixels' halo, on the crop.
struct GlintHalo {
  Image near;
};

// mask_occluders' region flags, dark and bright pixels, and the points
// whose principal axis may be a cable.
struct OccluderBuffers {
  std::vector<float> flags;
  std::vector<int> dark, bright;
  std::vector<Point2d> pts;
};

}  // namespace

OccluderMask mask_occluders(DiscPixels& px, double radius, double heading, double blur_px,
                            const Point2d& motion, const std::vector<Point2d>& ring_gaps) {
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
  OccluderBuffers& buffers = thread_buffers<OccluderBuffers>();
  std::vector<float>& flags = buffers.flags;
  flags.resize(px.value.size());
  test_regions(px.dx.data(), px.dy.data(), px.value.data(), px.weight.data(), px.at_top.data(),
               static_cast<int>(px.count), t, flags.data());
  std::vector<int>& dark = buffers.dark;
  std::vector<int>& bright = buffers.bright;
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
  std::vector<Point2d>& pts = buffers.pts;
  pts.clear();
  for (int i : dark) pts.emplace_back(px.dx[i], px.dy[i]);
  for (const Point2d& g : ring_gaps) pts.push_back(g);
  if (pts.size() < 3) return out;
  // The points' principal axis: a cable when they spread along it and
  // hardly across.
  double mx = 0, my = 0;
  for (const Point2d& p : pts) {
    mx += p.x;
    my += p.y;
  }
  mx /= pts.size();
  my /= pts.size();
  double sxx = 0, sxy = 0, syy = 0;
  for (const Point2d& p : pts) {
    const double ex = p.x - mx, ey = p.y - my;
    sxx += ex * ex;
    sxy += ex * ey;
    syy += ey * ey;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // major axis
  double nx = -std::sin(angle), ny = std::cos(angle);  // its normal
  double offset = nx * mx + ny * my;
  double across = 0, along_lo = 1e9, along_hi = -1e9;
  for (const Point2d& p : pts) {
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
    // The ring's gaps alone, where the disc's dark pixels made no line.
    const Chord chord = chord_from_gaps(ring_gaps, motion);
    if (chord.ok) {
      // Tested on the chord's core (the gaps make the cable look wider
      // than it is where it crosses the ring aslant).
      const double core = std::max(1.0, kChordCoreShare * chord.half_width);
      const double dark_level = px.black + 0.5 * span;
      int on = 0, dark_on = 0;
      for (size_t i = 0; i < px.count; ++i) {
        if (px.weight[i] <= 0 || std::abs(chord.nx * px.dx[i] + chord.ny * px.dy[i] - chord.offset) > core)
          continue;
        ++on;
        dark_on += px.value[i] < dark_level;
      }
        if (on > 0 && dark_on >= kChordDarkShare * on) {
        out.line = true;
        nx = chord.nx;
        ny = chord.ny;
        offset = chord.offset;
        across = chord.half_width;
      }
    }
  }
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

int mask_glints(DiscPixels& px, const Image& raw, double halo) {
  if (px.clipped == 0 || px.white_clips || raw.empty()) return 0;
  // The clipped pixels' halo, on the crop.
  Image& near = thread_buffers<GlintHalo>().near;
  near.create(raw.size(), kGray8);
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
