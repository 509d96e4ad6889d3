#include "decode/pose_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "decode/disc_pixels.hpp"
#include "decode/heading_fit.hpp"
#include "decode/marker_geometry.hpp"
#include "decode/occluder_mask.hpp"
#include "decode/ringness_image.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

// Per-thread scratch: decode_pose runs once per robot per frame.
struct Scratch {
  Image raw, balanced, ringness;
  DiscPixels disc;
};

Scratch& scratch() { return thread_buffers<Scratch>(); }

// The ring's broken rays on its mid-line, for read_marker.
struct RingGaps {
  std::vector<Point2d> points;
};

bool reject(DecodeDiagnostics* diag, mrt_reject_reason reason, const char* why) {
  if (diag) {
    diag->reason = reason;
    diag->reject = why;
  }
  return false;
}

int floor_even(double v) {
  const int i = static_cast<int>(std::floor(v));
  return i - (i & 1);
}

// The disc pixels a marker is read from: inside 0.78 R, short of the
// ring's inner edge (0.84 R).
constexpr double kDiscRadius = 0.78;
constexpr double kRingMidLine = 0.5 * (marker::kRingInner + marker::kRingOuter);
// Headings closer than this read the same cells (0.5 deg: under 0.08 px at
// the barcode's far corner for R = 13).
constexpr double kSameHeading = 0.5 * M_PI / 180;
// ... and closer than this for an ID with kSureEvidence times the evidence
// it needs (2 deg: 0.3 px at the corner; such an ID holds over 1 px).
constexpr double kSureHeading = 2.0 * M_PI / 180, kSureEvidence = 16;
// How far a glint's glow reaches beyond its clipped heart, px, before blur.
constexpr double kGlintHaloPx = 2.0;
// How far off a cable's band a ring gap may lie and still be the cable's, px.
constexpr double kCableGapSlackPx = 1.0;
// The marker scales tried against the ring's R where that may be off
// (clipped white, poor fit), and how much smaller a scale's residual must
// be to be taken.
constexpr double kScaleSteps[] = {0.94, 0.97, 1.03, 1.06};
constexpr double kScaleScoreGain = 0.01;

// What the disc says at one marker scale: the levels, the heading from the
// pentagon, and where that holds, heading and cells refined together.
struct MarkerRead {
  double radius = 0;                // the marker's R used, px
  TemplateBlur tblur;
  double black = 0, white = 0;
  bool contrast = false;            // enough disc pixels, black and white apart
  HeadingFit head;                  // from the pentagon alone
  double pentagon_correlation = 0;
  bool pentagon = false;            // the pentagon read (heading known)
  HeadingFit fine;                  // heading with the cells
  BarcodeRead code;
  double model_correlation = 0;     // the whole marker, the cells as read, against the pixels
  int id = -1;                      // the ID where the cells make it surely enough, else -1
  double needed_evidence = 0;       // what an ID of this read needs (the fit's quality raises it)
  bool cells_fit = false;           // the cells as read make a marker (an ID left unknown for evidence alone)
  double correlation = 0;           // the model reported: with the ID's cells, else the pentagon's
  int cable_gaps = 0;               // the ring's broken rays a cable across the marker explains
};

// The cells read at `head`, heading and cells refined together, the
// model's correlation, and the ID where the cells make it surely enough.
void read_cells(const DiscPixels& disc, double R, const HeadingFit& head, const TemplateBlur& tblur,
                const CellBlur& cblur, const DecodeThresholds& th, MarkerRead& m) {
  BarcodeRead code = read_barcode(disc, R, head.heading, cblur, th.cells);
  // Heading and cells refined together: the whole marker pins the heading
  // better than the pentagon alone, with the cells as read (their darkness
  // while the ID is not certain yet), and the cells are read again at the
  // better heading, until the ID holds.
  HeadingFit fine = head;
  // The ID whose cells fine's sums were drawn with (-2: not an ID's).
  int fine_ink_id = -2;
  for (int round = 0; round < 2 && code.ok; ++round) {
    const MarkerInk ink = code.id >= 0 ? MarkerInk::of_id(code.id) : MarkerInk::of_cells(code.darkness);
    const int ink_id = code.id >= 0 ? code.id : -2;
    const HeadingFit next = refine_heading(disc, R, fine.heading, ink, tblur);
    if (!next.ok) break;
    // A heading that hardly moved reads the same cells; one that moved a
    // little does too where the ID stood out far.
    const double moved = std::abs(std::remainder(next.heading - fine.heading, 2 * M_PI));
    const bool sure = code.id >= 0 && code.evidence >= kSureEvidence * th.cells.min_evidence && moved < kSureHeading;
    if (moved < kSameHeading || sure) {
      fine = next;
      fine_ink_id = ink_id;
      if (code.id >= 0) break;
      continue;
    }
    const BarcodeRead again = read_barcode(disc, R, next.heading, cblur, th.cells);
    if (!again.ok) break;
    fine = next;
    fine_ink_id = ink_id;
    const bool held = again.id >= 0 && again.id == code.id;
    code = again;
    if (held) break;
  }
  m.fine = fine;
  m.code = code;
  // The refinement's own sums where it ended on this ID's model at this
  // heading (the common case), else the model summed here.
  const bool refined_with_id = code.ok && code.id >= 0 && fine.has_sums && fine_ink_id == code.id;
  m.model_correlation =
      refined_with_id ? correlation_of(fine.sums)
                      : marker_correlation(disc, R, fine.heading, MarkerInk::of_id(code.ok ? code.id : -1), tblur);
  m.id = code.ok ? code.id : -1;
  m.correlation = m.model_correlation;
  double needed = th.cells.min_evidence;
  const bool contaminated = code.outliers > th.outlier_share;
  if (contaminated) needed *= th.evidence_outlier_factor;
  // (Without a read ID the model correlated is the pentagon's: the cells'
  // own fit says how well the marker model holds.)
  const double model_fit = m.id >= 0 ? m.model_correlation : code.fit_correlation;
  // Where outliers already raised the bar, the fit is judged without them
  // (the cells' robust fit): the whole model's correlation counts the same
  // glint or cable pixels a second time.
  const double fit_for_bar = contaminated ? code.fit_correlation : model_fit;
  if (fit_for_bar < th.poor_fit_correlation) needed *= th.evidence_poor_fit_factor;
  m.needed_evidence = needed;
  m.cells_fit = code.ok && model_fit >= th.min_marker_correlation;
  if (m.id >= 0) {
    // The cells read do not make this marker, or not surely enough: an ID
    // not to be trusted.
    if (m.model_correlation < th.min_marker_correlation || code.evidence < needed) {
      m.id = -1;
      m.correlation = marker_correlation(disc, R, fine.heading, MarkerInk::pentagon_only(), tblur);
    }
  }
}

// The camera edges in a crop whose top-left is frame pixel (x0, y0): the
// white balance grid's region edges (by default the 2 x 2 camera tiles).
// A crop holds at most one of each way but where regions are narrower than
// it; then the one nearest its centre.
RegionSplit region_split(const DecoderConfig& cfg, int x0, int y0, int size) {
  RegionSplit split;
  if (!cfg.white_balance) return split;
  const RegionGrid& grid = cfg.white_balance->grid;
  auto nearest_edge = [size](int origin, int side, int parts) {
    int best = -1;
    for (int k = 1; k < parts; ++k) {
      const int at = k * side - origin;
      if (at <= 0 || at >= size) continue;
      if (best < 0 || std::abs(2 * at - size) < std::abs(2 * best - size)) best = at;
    }
    return best;
  };
  split.x = nearest_edge(x0, grid.region_width, grid.cols);
  split.y = nearest_edge(y0, grid.region_height, grid.rows);
  return split;
}

// The levels each side's pixels are to be divided by, from a read across
// a camera edge: each side's site values over the fitted model's. False
// where every side's are within th.side_level_deadband of the side with
// the most pixels, site by site (two matched cameras, or one camera's grid
// regions): the read stands. (The sites' own levels stray a few per cent
// from the model alike on both sides: the disc's site gains as measured.)
// The levels are taken relative to the darkest, so that no value grows: a
// clipped pixel stays the brightest of its side, and every value stays
// within the sensor's range.
bool side_levels_of(const BarcodeRead& code, const DecodeThresholds& th, RegionSplit& split) {
  int ref = 0;
  for (int side = 1; side < 4; ++side)
    if (code.side_pixels[side] > code.side_pixels[ref]) ref = side;
  auto measured = [](float k) { return k > 0.25f && k < 4.0f; };
  bool differ = false;
  float darkest = 1.0f;
  for (int side = 0; side < 4; ++side) {
    if (code.side_pixels[side] == 0) continue;
    for (int site = 0; site < 4; ++site) {
      const float k = code.side_scale[side][site], k_ref = code.side_scale[ref][site];
      if (!measured(k)) continue;
      split.level[side][site] = k;
      darkest = std::min(darkest, k);
      if (side != ref && measured(k_ref)) differ |= std::abs(k / k_ref - 1.0) > th.side_level_deadband;
    }
  }
  for (auto& side : split.level)
    for (float& level : side) level /= darkest;
  return differ;
}

// A read again on levelled sides replaces the first where it reads an ID
// the first did not, or the same or another more surely; where neither
// reads one, where its model fits better. Its ID must clear
// th.second_read_evidence_factor times the evidence it needs.
bool better_levelled(const MarkerRead& first, const MarkerRead& again, const DecodeThresholds& th) {
  if (!again.code.ok) return false;
  if (again.id >= 0 && again.code.evidence >= th.second_read_evidence_factor * again.needed_evidence)
    return first.id < 0 || again.code.evidence > first.code.evidence;
  return first.id < 0 && again.id < 0 && again.model_correlation > first.model_correlation;
}

MarkerRead read_marker(Scratch& s, const Rect& valid, const RegionSplit& split, const RingFit& ring, double R,
                       const DecodeThresholds& th) {
  MarkerRead m;
  m.radius = R;
  const MarkerFrame& frame = ring.frame;
  // Site gains from where the blurred ring colour does not reach.
  const double core_r = std::max(0.3 * R, marker::kRingInner * R - 1.0 - 2.5 * ring.blur.sigma);
  collect_disc_pixels(s.raw, valid, frame, kDiscRadius * R, core_r, s.disc, split);
  m.black = s.disc.black;
  m.white = s.disc.white;
  m.contrast = static_cast<int>(s.disc.count) >= th.min_disc_pixels && s.disc.white - s.disc.black >= th.min_disc_contrast;
  if (!m.contrast) return m;

  m.tblur = template_blur(ring.blur, frame);
  const TemplateBlur& tblur = m.tblur;
  mask_glints(s.disc, s.raw, kGlintHaloPx + 1.5 * ring.blur.sigma);
  HeadingFit head = fit_heading(s.disc, R, tblur);
  // A cable or a glint over the marker: its pixels out, and the heading
  // again without them.
  std::vector<Point2d>& gaps = thread_buffers<RingGaps>().points;
  gaps.clear();
  for (int k = 0; k < kRingRays; ++k) {
    if (!((ring.broken_rays >> k) & 1)) continue;
    // On the ring's mid-line, in the fitted frame.
    gaps.emplace_back(kRingMidLine * R * ray_dx(k), kRingMidLine * R * ray_dy(k));
  }
  if (head.ok) {
    const OccluderMask occluder =
        mask_occluders(s.disc, R, head.heading, ring.blur.sigma, Point2d(tblur.motion_x, tblur.motion_y), gaps,
                       FloorView{&s.raw, valid, frame});
    if (occluder.line)
      for (const Point2d& g : gaps)
        m.cable_gaps += std::abs(occluder.line_nx * g.x + occluder.line_ny * g.y - occluder.line_offset) <=
                        occluder.half_width + kCableGapSlackPx;
    if (occluder.masked > 0) {
      const HeadingFit again = fit_heading(s.disc, R, tblur);
      if (again.ok)
        head = again;
      else
        head.has_sums = false;  // summed over pixels since masked
    }
  }
  m.head = head;
  // The pentagon fit's own sums where it ended on a vertex (the common
  // case), else the pentagon summed here.
  m.pentagon_correlation = !head.ok      ? 0
                           : head.has_sums ? correlation_of(head.sums)
                                           : marker_correlation(s.disc, R, head.heading, MarkerInk::pentagon_only(), tblur);
  m.pentagon = head.ok && head.score >= th.min_pentagon_score && m.pentagon_correlation >= th.min_pentagon_correlation;
  if (!m.pentagon) return m;

  const CellBlur cblur = cell_blur(ring.blur, tblur);
  read_cells(s.disc, R, head, tblur, cblur, th, m);
  return m;
}

// The scale of R (1 or one of kScaleSteps) at which the marker as read
// matches `disc` best, by the heading fit's score. A scale moves the
// heading's optimum by a fraction of a degree, so each scale is matched at
// the heading read and only the best of them is refined (5 to 8 template
// sums where refining each took 16 or more).
double best_marker_scale(const DiscPixels& disc, double R, const MarkerRead& read) {
  const MarkerInk ink = read.code.id >= 0 ? MarkerInk::of_id(read.code.id) : MarkerInk::of_cells(read.code.darkness);
  double best_scale = 1.0, best_match = -HUGE_VAL;
  for (double f : kScaleSteps) {
    const double m = marker_match(disc, R * f, read.fine.heading, ink, read.tblur);
    if (m > best_match) {
      best_match = m;
      best_scale = f;
    }
  }
  const HeadingFit h = refine_heading(disc, R * best_scale, read.fine.heading, ink, read.tblur);
  return h.ok && h.score > read.fine.score + kScaleScoreGain ? best_scale : 1.0;
}

}  // namespace

RadiusRange DecoderConfig::radii() const {
  RadiusRange r;
  r.nominal = radius_px;
  r.min = radius_min_px > 0 ? radius_min_px : MRT_RADIUS_RANGE_LOW * radius_px;
  r.max = radius_max_px > 0 ? radius_max_px : MRT_RADIUS_RANGE_HIGH * radius_px;
  return r;
}

bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out) {
  return decode_pose(src, cfg, cluster, out, nullptr);
}

bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out, DecodeDiagnostics* diag) {
  const DecodeThresholds& th = cfg.thresholds;
  const RadiusRange radii = cfg.radii();
  if (diag) {
    *diag = DecodeDiagnostics{};
    diag->x = cluster.x;
    diag->y = cluster.y;
  }
  if (src.empty()) return reject(diag, MRT_REJECT_OTHER, "empty source");
  if (!(radii.nominal >= 3 && radii.nominal <= 500) || !(radii.min > 0) || !(radii.max >= radii.min) ||
      !(radii.max <= 1000))
    return reject(diag, MRT_REJECT_OTHER, "radius out of range");
  // Read as an int: loading an out-of-range value as the enum is undefined.
  int bayer = 0;
  static_assert(sizeof bayer == sizeof cfg.bayer, "mrt_bayer is int-sized");
  std::memcpy(&bayer, &cfg.bayer, sizeof bayer);
  if (bayer < MRT_BAYER_GRBG || bayer > MRT_BAYER_GBRG) return reject(diag, MRT_REJECT_OTHER, "unknown Bayer pattern");
  if (!std::isfinite(cluster.x) || !std::isfinite(cluster.y)) return reject(diag, MRT_REJECT_OTHER, "non-finite centre");
  if (cluster.color < 0 || cluster.color >= std::clamp(cfg.num_colors, 1, 2))
    return reject(diag, MRT_REJECT_OTHER, "colour not configured");
  const double R0 = radii.nominal;
  if (cluster.x < -R0 || cluster.y < -R0 || cluster.x > src.width() - 1 + R0 || cluster.y > src.height() - 1 + R0)
    return reject(diag, MRT_REJECT_OTHER, "centre outside the frame");

  // Even crop origin: the crop has the frame's Bayer pattern.
  Scratch& s = scratch();
  const double r_reach = std::max(radii.max, R0);
  const int half = static_cast<int>(std::ceil(1.85 * r_reach)) + 3;
  const int x0 = floor_even(cluster.x - half), y0 = floor_even(cluster.y - half);
  const int size = 2 * half + 2;
  src.copy_crop(x0, y0, size, size, s.raw);
  // The ring colour is read white balanced. The disc is not: its reading
  // measures each site's own white and black (collect_disc_pixels), and
  // balancing would only move a clipped channel's flat white.
  const Image* ring_colours = &s.raw;
  if (cfg.white_balance && !cfg.white_balance->identity()) {
    s.raw.copyTo(s.balanced);
    apply_white_balance(s.balanced, x0, y0, cfg.bayer, *cfg.white_balance);
    ring_colours = &s.balanced;
  }
  const Rect valid = Rect(-x0, -y0, src.width(), src.height()) & Rect(0, 0, size, size);
  // Ringness straight from the mosaic, first only around the start, which
  // is all the first narrow pass reads; the whole crop when the ring is off
  // the start or of another size.
  const double sx = cluster.x - x0, sy = cluster.y - y0;
  const Rect near = near_ring_box(sx, sy, radii);
  // Outside `near` the first pass leaves the ringness as it was: 0 here, not
  // an earlier crop's. Something reads past `near` (a noise frame balanced by
  // white balance gains gave a pose or none by what malloc left there);
  // until it is found, what it reads is at least always the same.
  s.ringness.create(s.raw.size(), kQuad8);
  s.ringness.setTo(0);  // (OpenCV's generic setTo cost ~10 k instructions here)
  ringness_from_mosaic(*ring_colours, cfg.bayer, cluster.color, s.ringness, &near);
  // Demosaiced values on the crop's outer pixel are extrapolated: keep off it.
  const Rect inner = valid & Rect(1, 1, size - 2, size - 2);
  RingFit ring = fit_ring(s.ringness, inner & near, radii, sx, sy, false);
  if (ring.needs_wide) {
    ringness_from_mosaic(*ring_colours, cfg.bayer, cluster.color, s.ringness);
    ring = fit_ring(s.ringness, inner, radii, sx, sy, true);
  }
  const double R = ring.radius;
  if (diag) {
    if (ring.ok) {
      diag->x = ring.frame.cx + x0;
      diag->y = ring.frame.cy + y0;
    }
    diag->ring_level = ring.level;
    diag->ring_residual = ring.residual;
    diag->r_inner = ring.r_inner;
    diag->r_outer = ring.r_outer;
    diag->radius = R;
    diag->axis_ratio = ring.frame.axis_ratio;
    diag->interior = ring.interior;
    diag->rays_visible = ring.rays_visible;
    diag->rays_good = ring.rays_good;
    diag->blur_sigma = ring.blur.sigma;
    diag->motion = ring.blur.motion;
  }
  if (!ring.ok) return reject(diag, MRT_REJECT_NO_RING, "no ring");
  if (ring.level < th.min_ring_level) return reject(diag, MRT_REJECT_RING_FAINT, "ring too faint");
  if (ring.rays_visible < ring.rays_total * th.min_visible_rays)
    return reject(diag, MRT_REJECT_RING_OUTSIDE, "ring mostly outside the frame");
  if (ring.rays_good < ring.rays_visible * th.min_good_rays)
    return reject(diag, MRT_REJECT_RING_BROKEN, "too few ring edges");
  if (R < radii.min * (1 - th.radius_tolerance) || R > radii.max * (1 + th.radius_tolerance))
    return reject(diag, MRT_REJECT_RADIUS, "ring radius out of range");
  if (ring.r_outer > 0) {
    // Blur moves the half-peak crossings apart but leaves their mid-point
    // on the ring's mid-line, which gave R.
    const double width = (ring.r_outer - ring.r_inner) / R;
    if (width < th.min_ring_width) return reject(diag, MRT_REJECT_RING_WIDTH, "ring band too thin");
    if (width > th.max_ring_width) return reject(diag, MRT_REJECT_RING_WIDTH, "ring band too wide");
  }
  if (ring.residual > th.max_residual_r * R + th.max_residual_px)
    return reject(diag, MRT_REJECT_RING_SHAPE, "ring edges ragged");
  if (ring.frame.axis_ratio < th.min_axis_ratio) return reject(diag, MRT_REJECT_RING_SHAPE, "ring too elliptic");
  if (ring.interior > th.max_interior) return reject(diag, MRT_REJECT_DISC_COLOURED, "disc not neutral");

  const double ring_q = static_cast<double>(ring.rays_good) / std::max(1, ring.rays_visible) *
                        std::exp(-std::pow(ring.residual / (0.03 * R + 0.1), 2));
  const MarkerFrame& frame = ring.frame;
  out.x = static_cast<float>(frame.cx + x0);
  out.y = static_cast<float>(frame.cy + y0);
  out.color = cluster.color == 1 ? MRT_COLOR_BLUE : MRT_COLOR_RED;
  out.radius = static_cast<float>(R);

  const RegionSplit split = region_split(cfg, x0, y0, size);
  MarkerRead read = read_marker(s, valid, split, ring, R, th);
  // The ring's edges sit where its colour reaches half its peak, and a
  // clipped white or a smeared ring moves them: the marker's own scale then
  // differs from the ring's by a few per cent, enough to put cells where
  // they are not. Where the white clips or the model fits poorly, the
  // marker is read again at the scale whose model matches it best. A read
  // with an ID is never traded for one without: without an ID the model is
  // drawn with the cells' darkness as read, which fits the pixels better for
  // that alone (exposure 2.0 x, 16 frames of 64 robots: 97.85 % read right
  // when it was traded, 98.63 % now, none wrong either way).
  if (read.code.ok && (s.disc.white_clips || read.model_correlation < th.poor_fit_correlation)) {
    const double scale = best_marker_scale(s.disc, R, read);
    if (scale != 1.0) {
      MarkerRead again = read_marker(s, valid, split, ring, R * scale, th);
      const bool loses_id = read.id >= 0 && again.id < 0;
      if (again.code.ok && again.model_correlation > read.model_correlation && !loses_id) read = again;
    }
  }
  // A marker across a camera edge is read again with each side on the
  // levels its camera gave it (exposure and white balance differ between
  // cameras), where the read found them to differ.
  if (split.any() && read.code.ok) {
    RegionSplit levelled = split;
    if (side_levels_of(read.code, th, levelled)) {
      MarkerRead again = read_marker(s, valid, levelled, ring, read.radius, th);
      if (better_levelled(read, again, th)) read = again;
    }
  }
  if (diag) {
    diag->black = read.black;
    diag->white = read.white;
    diag->pentagon_score = read.head.score;
    diag->pentagon_correlation = read.pentagon_correlation;
  }
  if (!read.contrast) return reject(diag, MRT_REJECT_NO_CONTRAST, "no black/white contrast in the disc");
  if (!read.pentagon) {
    // No pentagon: a clean ring around black and white is still a robot,
    // of unknown heading and ID.
    // (The rays a cable broke count: a cable over the pentagon is the
    // likeliest reason it is unreadable.)
    if (ring.rays_good + read.cable_gaps < ring.rays_visible * th.min_good_rays_without_pentagon)
      return reject(diag, MRT_REJECT_NOT_A_MARKER, "no pentagon");
    if (ring_q < th.min_ring_quality_unread)
      return reject(diag, MRT_REJECT_NOT_A_MARKER, "no pentagon, and a ragged ring");
    out.heading = std::numeric_limits<float>::quiet_NaN();
    out.id = MRT_ID_UNKNOWN;
    out.confidence = static_cast<float>(std::clamp(0.2 * ring_q, 0.0, 1.0));
    if (diag) diag->reject = "";
    return true;
  }
  // The marker's own scale where it was read at another than the ring's.
  out.radius = static_cast<float>(read.radius);
  const BarcodeRead& code = read.code;
  const int id = read.id;
  const double ncc = read.correlation;
  if (diag) {
    diag->id_margin = code.margin;
    diag->id_evidence = code.evidence;
    diag->fit_correlation = code.fit_correlation;
    diag->ambiguous_cells = code.ambiguous_cells;
    diag->barcode_residual = code.residual;
    diag->barcode_outliers = code.outliers;
    diag->marker_score = read.fine.score;
    diag->correlation = ncc;
  }
  const bool heading_known = id >= 0 || read.pentagon_correlation >= th.min_heading_correlation;
  if (!heading_known && id < 0 && ring_q < th.min_ring_quality_unread)
    return reject(diag, MRT_REJECT_NOT_A_MARKER, "neither heading nor ID read, and a ragged ring");
  out.heading = heading_known ? static_cast<float>(frame.heading_to_image(read.fine.heading))
                              : std::numeric_limits<float>::quiet_NaN();
  out.id = id < 0 ? MRT_ID_UNKNOWN : id + (cluster.color == 1 ? 64 : 0);
  out.id_evidence = id < 0 ? 0.0f : static_cast<float>(code.evidence);
  if (heading_known && read.cells_fit) {
    // The cells were read at a heading that holds: the IDs they allow, for
    // the frame to rule out those other robots hold (also where an ID was
    // read: should another robot hold it surely, resolve_id_conflicts takes
    // it from this one, and the rest of the list may still tell).
    IdAlternatives& alt = out.alternatives;
    const int colour_offset = cluster.color == 1 ? 64 : 0;
    for (int k = 0; k < code.num_candidates; ++k)
      alt.ids[k] = IdCandidate{code.candidates[k].id + colour_offset, code.candidates[k].behind};
    alt.count = code.num_candidates;
    alt.unlisted_behind = code.unlisted_behind;
    alt.needed_evidence = read.needed_evidence;
  }
  const double model_q = std::clamp((ncc - 0.5) / 0.5, 0.0, 1.0);
  const double id_q = id < 0 ? 0.0 : std::clamp(code.margin / 0.25, 0.0, 1.0);
  out.confidence = static_cast<float>(std::clamp(ring_q * model_q * (0.5 + 0.5 * id_q), 0.0, 1.0));
  if (diag) diag->reject = "";
  return true;
}

}  // namespace decode
}  // namespace mrt
