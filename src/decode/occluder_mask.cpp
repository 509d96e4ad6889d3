#include "decode/occluder_mask.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "decode/image.hpp"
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

// A run of neighbouring ring gaps: angles first .. last (around the
// circle), and how many.
struct GapRun {
  double first, last;
  int count;
};

// The ring gaps' runs, longest first, into `runs` (`angle`: scratch).
void gap_runs(const std::vector<Point2d>& gaps, std::vector<double>& angle, std::vector<GapRun>& runs) {
  runs.clear();
  if (gaps.size() < 2) return;
  angle.clear();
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
  std::stable_sort(runs.begin(), runs.end(), [](const GapRun& a, const GapRun& b) { return a.count > b.count; });
}

// The line n . (dx, dy) = offset as a chord (half width unknown).
Chord line_chord(double nx, double ny, double offset) {
  Chord c;
  c.nx = nx;
  c.ny = ny;
  c.offset = offset;
  c.ok = true;
  return c;
}

// The chord through the middles of two runs of gaps on the circle of
// radius r; not ok where it is shorter than r (it cuts the ring's edge
// only, not the disc) or runs along a smear of `motion`.
Chord chord_between(const GapRun& a, const GapRun& b, double r, const Point2d& motion) {
  Chord c;
  const GapRun* runs[2] = {&a, &b};
  Point2d mid[2];
  double half = 0;
  for (int k = 0; k < 2; ++k) {
    double extent = runs[k]->last - runs[k]->first;
    if (extent < 0) extent += 2 * M_PI;
    const double centre = runs[k]->first + 0.5 * extent;
    mid[k] = Point2d(r * std::cos(centre), r * std::sin(centre));
    // One ray's spacing wider than the rays that missed the ring.
    half = std::max(half, 0.5 * r * (extent + 2 * M_PI / 64));
  }
  const Point2d d = mid[1] - mid[0];
  const double len = std::hypot(d.x, d.y);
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

// The cable's chord from the two longest runs of gaps on the circle of
// radius r (of kMinGapRun or more each; a neighbour or smear adds short
// ones, and two alike after the longest leave it open).
Chord chord_from_gaps(const std::vector<GapRun>& runs, double r, const Point2d& motion) {
  if (runs.size() < 2 || (runs.size() > 2 && runs[2].count == runs[1].count) || runs[1].count < kMinGapRun)
    return Chord{};
  return chord_between(runs[0], runs[1], r, motion);
}

// The floor test of a cable: along the chord beyond both ends of the
// ring, from kFloorFrom - 1 to kFloorTo - 1 R past where it leaves the
// ring, a profile across it every pixel, kFloorAcross px either side. A
// profile shows the cable where its darkest point is below
// kFloorDarkShare of the profile's ends (the floor beside the cable); a
// side shows it where kFloorSureShare of its profiles do; and the darkest
// points lie on one line, within kFloorSpreadPx. (The renderer's cable:
// 30 levels on a floor of ~120; 2 px wide and blurred, about half the
// floor at its middle.)
constexpr double kFloorFrom = 1.2, kFloorTo = 1.7;
constexpr int kFloorAcross = 5;
constexpr double kFloorDarkShare = 0.75, kFloorSureShare = 0.7, kFloorSpreadPx = 1.5;
// A chord further than this from the centre (in R) crosses too little of
// the disc to be tested (nor to hide a cell).
constexpr double kMaxChordOffsetR = 0.8;

// The 2 x 2 crop pixels about a marker-frame point (one of each Bayer
// site, whatever the mosaic): their sum, a grey level, and the brightest,
// dark only where every channel is, as a cable is and a red or blue ring
// is not. Both -1 where they leave the frame (beyond its edge the crop is
// black, no floor).
struct FloorLevel {
  int sum = -1, brightest = -1;
};
FloorLevel floor_level(const FloorView& floor, double u, double v) {
  const MarkerFrame& f = floor.frame;
  const double x = f.cx + f.i00 * u + f.i01 * v - 0.5, y = f.cy + f.i01 * u + f.i11 * v - 0.5;
  if (!(x >= floor.valid.x && y >= floor.valid.y && x < floor.valid.x + floor.valid.width - 1 &&
        y < floor.valid.y + floor.valid.height - 1))
    return FloorLevel{};
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  const uint8_t* r0 = floor.crop->ptr<uint8_t>(iy);
  const uint8_t* r1 = floor.crop->ptr<uint8_t>(iy + 1);
  return FloorLevel{r0[ix] + r0[ix + 1] + r1[ix] + r1[ix + 1],
                    std::max(std::max(r0[ix], r0[ix + 1]), std::max(r1[ix], r1[ix + 1]))};
}

// Dark beside `beside`: in grey and in every channel.
bool darker(const FloorLevel& at, const FloorLevel& beside) {
  return at.sum < kFloorDarkShare * beside.sum && at.brightest < kFloorDarkShare * beside.brightest;
}

// The principal axis of `pts` (nx, ny: its normal; offset = n . centroid).
void principal_axis(const std::vector<Point2d>& pts, double& nx, double& ny, double& offset) {
  double mx = 0, my = 0;
  for (const Point2d& d : pts) {
    mx += d.x;
    my += d.y;
  }
  mx /= static_cast<double>(pts.size());
  my /= static_cast<double>(pts.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const Point2d& d : pts) {
    sxx += (d.x - mx) * (d.x - mx);
    sxy += (d.x - mx) * (d.y - my);
    syy += (d.y - my) * (d.y - my);
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  nx = -std::sin(angle);
  ny = std::cos(angle);
  offset = nx * mx + ny * my;
}

// A profile's darkest point, its side of the ring (0, 1) and its dip's
// width; cable_on_floor's dips and the points it fits a line to.
struct FloorDip {
  Point2d at;
  int side, width;
};
struct FloorBuffers {
  std::vector<FloorDip> dips;
  std::vector<Point2d> on;
};

// Where the floor shows `c`'s cable beyond both ends of the ring: the
// line through the profiles' darkest points replaces c's, and its half
// width is the dips' (half their width below half their depth). False
// where either side does not show it (a dark floor hides a cable too).
bool cable_on_floor(const FloorView& floor, double radius, Chord& c) {
  if (std::abs(c.offset) > kMaxChordOffsetR * radius) return false;
  const double tx = c.ny, ty = -c.nx;  // along the chord
  const double enter = std::sqrt(radius * radius - c.offset * c.offset);
  FloorBuffers& buffers = thread_buffers<FloorBuffers>();
  std::vector<FloorDip>& dips = buffers.dips;
  dips.clear();
  int profiles[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const double sign = side ? 1 : -1;
    int dark = 0, missed = 0;
    const double s0 = enter + (kFloorFrom - 1) * radius, s1 = enter + (kFloorTo - 1) * radius;
    const int steps = static_cast<int>(s1 - s0) + 1;
    for (double s = s0; s <= s1; s += 1.0) {
      // (Most chords are no cable: stop where this side can no longer show one.)
      if (missed > (1 - kFloorSureShare) * steps) return false;
      const double bu = c.offset * c.nx + sign * s * tx, bv = c.offset * c.ny + sign * s * ty;
      FloorLevel prof[2 * kFloorAcross + 1];
      bool inside = true;
      for (int w = -kFloorAcross; w <= kFloorAcross && inside; ++w) {
        prof[w + kFloorAcross] = floor_level(floor, bu + w * c.nx, bv + w * c.ny);
        inside = prof[w + kFloorAcross].sum >= 0;
      }
      if (!inside) {
        ++missed;
        continue;
      }
      ++profiles[side];
      int lowest = 0;
      for (int w = 1; w <= 2 * kFloorAcross; ++w)
        if (prof[w].sum < prof[lowest].sum) lowest = w;
      const FloorLevel& left = prof[0];
      const FloorLevel& right = prof[2 * kFloorAcross];
      const FloorLevel beside{(left.sum + right.sum) / 2, (left.brightest + right.brightest) / 2};
      if (lowest == 0 || lowest == 2 * kFloorAcross || !darker(prof[lowest], beside)) {
        ++missed;
        continue;
      }
      ++dark;
      // The dip's width below half its depth.
      const double half = 0.5 * (beside.sum + prof[lowest].sum);
      int width = 0;
      for (int w = 0; w <= 2 * kFloorAcross; ++w) width += prof[w].sum < half;
      const double at = lowest - kFloorAcross;
      dips.push_back({Point2d(bu + at * c.nx, bv + at * c.ny), side, width});
    }
    if (profiles[side] < 3 || dark < kFloorSureShare * profiles[side]) return false;
  }
  // One straight cable through both sides' dips: their principal axis,
  // fitted again without the dips off it (another cable or a neighbour's
  // ring in a profile), which must leave each side kFloorSureShare of its
  // profiles.
  std::vector<Point2d>& on = buffers.on;
  on.resize(dips.size());
  for (size_t k = 0; k < dips.size(); ++k) on[k] = dips[k].at;
  double nx, ny, offset;
  principal_axis(on, nx, ny, offset);
  int kept[2] = {0, 0};
  double widths = 0;
  on.clear();
  for (const FloorDip& d : dips) {
    if (std::abs(nx * d.at.x + ny * d.at.y - offset) > kFloorSpreadPx) continue;
    on.push_back(d.at);
    ++kept[d.side];
    widths += d.width;
  }
  if (kept[0] < kFloorSureShare * profiles[0] || kept[1] < kFloorSureShare * profiles[1]) return false;
  principal_axis(on, nx, ny, offset);
  for (const Point2d& d : on)
    if (std::abs(nx * d.x + ny * d.y - offset) > kFloorSpreadPx) return false;
  c.nx = nx;
  c.ny = ny;
  c.offset = offset;
  c.half_width = std::max(0.5, 0.5 * widths / static_cast<double>(on.size()));
  return true;
}

// At most this many runs of gaps are paired for the floor test (the
// longest), so at most 6 pairs.
constexpr size_t kMaxFloorRuns = 4;

// The first chord between two runs of gaps on the circle of radius r, the
// runs with the most gaps first, that the floor shows as a cable
// (cable_on_floor); not ok where none.
Chord floor_chord(const std::vector<GapRun>& runs, double r, const Point2d& motion, const FloorView& floor,
                  double radius) {
  const size_t paired = std::min(runs.size(), kMaxFloorRuns);
  for (size_t i = 0; i < paired; ++i)
    for (size_t j = i + 1; j < paired; ++j) {
      Chord c = chord_between(runs[i], runs[j], r, motion);
      if (c.ok && cable_on_floor(floor, radius, c)) return c;
    }
  return Chord{};
}

// The floor circle a cable crosses twice: kFloorCircleR R from the centre
// (beyond the ring's blur, within the crop), kFloorCirclePoints samples
// around it (1.15 px apart at R = 13: a 2 px cable darkens one or two);
// a crossing is a run of samples darker than the circle's median (darker()).
// At most kMaxFloorDips crossings are paired.
constexpr double kFloorCircleR = 1.35;
constexpr int kFloorCirclePoints = 96;
constexpr size_t kMaxFloorDips = 4;

// cos and sin of n angles around the circle.
template <int n>
struct UnitCircle {
  double c[n], s[n];
  UnitCircle() {
    for (int k = 0; k < n; ++k) {
      c[k] = std::cos(2 * M_PI * k / n);
      s[k] = std::sin(2 * M_PI * k / n);
    }
  }
};

// The first chord between two dark crossings of the floor circle that
// passes through the disc and that the floor shows as a cable
// (cable_on_floor); not ok where none.
Chord floor_circle_chord(const FloorView& floor, double radius) {
  const double r = kFloorCircleR * radius;
  FloorLevel level[kFloorCirclePoints];
  int sums[kFloorCirclePoints], brightest[kFloorCirclePoints];
  static const UnitCircle<kFloorCirclePoints> kCircle;
  for (int k = 0; k < kFloorCirclePoints; ++k) {
    level[k] = floor_level(floor, r * kCircle.c[k], r * kCircle.s[k]);
    if (level[k].sum < 0) return Chord{};  // the circle leaves the frame
    sums[k] = level[k].sum;
    brightest[k] = level[k].brightest;
  }
  // The floor's level: the circle's median (a cable covers a few samples).
  constexpr int kMid = kFloorCirclePoints / 2;
  std::nth_element(sums, sums + kMid, sums + kFloorCirclePoints);
  std::nth_element(brightest, brightest + kMid, brightest + kFloorCirclePoints);
  const FloorLevel median{sums[kMid], brightest[kMid]};
  // Runs of dark samples, from a bright one on (none bright: no floor).
  int start = -1;
  for (int k = 0; k < kFloorCirclePoints && start < 0; ++k)
    if (!darker(level[k], median)) start = k;
  if (start < 0) return Chord{};
  Point2d dips[kMaxFloorDips];
  size_t num_dips = 0;
  for (int k = 1, first = -1; k <= kFloorCirclePoints; ++k) {
    const int at = (start + k) % kFloorCirclePoints;
    const bool dark = k < kFloorCirclePoints && darker(level[at], median);
    if (dark && first < 0) first = k;
    if (!dark && first >= 0) {
      // More: a textured floor, or neighbours all round.
      if (num_dips == kMaxFloorDips) return Chord{};
      const double a = 2 * M_PI * (start + 0.5 * (first + k - 1)) / kFloorCirclePoints;
      dips[num_dips++] = Point2d(r * std::cos(a), r * std::sin(a));
      first = -1;
    }
  }
  for (size_t i = 0; i < num_dips; ++i)
    for (size_t j = i + 1; j < num_dips; ++j) {
      const Point2d d = dips[j] - dips[i];
      const double len = std::hypot(d.x, d.y);
      const double nx = -d.y / len, ny = d.x / len;
      Chord c = line_chord(nx, ny, nx * dips[i].x + ny * dips[i].y);
      if (cable_on_floor(floor, radius, c)) return c;
    }
  return Chord{};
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
  std::vector<double> gap_angles;
  std::vector<GapRun> gap_runs;
};

}  // namespace

OccluderMask mask_occluders(DiscPixels& px, double radius, double heading, double blur_px,
                            const Point2d& motion, const std::vector<Point2d>& ring_gaps,
                            const FloorView& floor) {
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
  double nx = 0, ny = 0, offset = 0, across = 0;
  if (pts.size() >= 3) {
    // The points' principal axis: a cable when they spread along it and
    // hardly across.
    principal_axis(pts, nx, ny, offset);
    double along_lo = 1e9, along_hi = -1e9;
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
  }
  const bool has_floor = floor.crop && !floor.crop->empty() && !floor.valid.empty();
  if (out.line && has_floor) {
    // The floor's dips give the line and the cable's width more closely
    // than the disc's dark pixels (those of its blurred edges widen it).
    Chord c = line_chord(nx, ny, offset);
    if (cable_on_floor(floor, radius, c)) {
      nx = c.nx;
      ny = c.ny;
      offset = c.offset;
      across = c.half_width;
    }
  }
  if (!out.line) {
    // The ring's gaps alone, where the disc's dark pixels made no line.
    // Any two runs of gaps (of one gap or more) where the floor shows the
    // cable beyond both; else the two longest, whose chord's core must be
    // dark.
    std::vector<GapRun>& runs = buffers.gap_runs;
    gap_runs(ring_gaps, buffers.gap_angles, runs);
    const double gap_r = ring_gaps.empty() ? 0 : std::hypot(ring_gaps[0].x, ring_gaps[0].y);
    Chord chord = has_floor ? floor_chord(runs, gap_r, motion, floor, radius) : Chord{};
    // A cable crossing the ring square breaks it at a ray or two each
    // side, which make no runs to pair: the floor alone, where the ring is
    // broken twice or more (as touching neighbours break it too, this
    // adds 2 % to arena64's host decode).
    if (has_floor && !chord.ok && ring_gaps.size() >= 2) chord = floor_circle_chord(floor, radius);
    if (!chord.ok && (chord = chord_from_gaps(runs, gap_r, motion)).ok) {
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
      chord.ok = on > 0 && dark_on >= kChordDarkShare * on;
    }
    if (chord.ok) {
      out.line = true;
      nx = chord.nx;
      ny = chord.ny;
      offset = chord.offset;
      across = chord.half_width;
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
