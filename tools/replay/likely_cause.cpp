#include "likely_cause.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace mrt::replay {
namespace {

std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

const char* reason_name(int reason) { return mrt_reject_reason_name(static_cast<mrt_reject_reason>(reason)); }

// Reasons that mean a ring-like shape was there but did not pass as a
// marker. The others are routine: clutter of the ring's colour without a
// ring (no ring), rings cut by the frame edge, one robot seen twice.
bool marker_like(int reason) {
  switch (reason) {
    case MRT_REJECT_NO_RING:
    case MRT_REJECT_RING_OUTSIDE:
    case MRT_REJECT_DUPLICATE:
    case MRT_REJECT_OTHER:
      return false;
    default:
      return true;
  }
}

// What a reason most likely means for the recording, after the colon.
std::string meaning(int reason) {
  switch (reason) {
    case MRT_REJECT_RING_FAINT:
      return "the rings are too faint against the noise: check the exposure and --colors";
    case MRT_REJECT_RING_BROKEN:
    case MRT_REJECT_NO_CONTRAST:
      return "the markers look out of focus or occluded: check the focus and what covers them";
    case MRT_REJECT_RING_WIDTH:
      return "the ring bands are too thin or too wide for a marker (filled shapes?)";
    case MRT_REJECT_RING_SHAPE:
      return "the rings are not round enough: a steep camera tilt or motion blur";
    case MRT_REJECT_DISC_COLOURED:
      return "the discs inside the rings have the ring's colour (solid discs, not markers?)";
    case MRT_REJECT_NOT_A_MARKER:
      return "black and white inside the rings, but no marker's pattern (another kind of marker?)";
    default:
      return "";
  }
}

std::string check_colours(const mrt_params& p) {
  const char* bayer = mrt_bayer_name(p.bayer);
  return std::string("check --bayer (") + (bayer ? bayer : "?") + " here), --colors and the exposure";
}

// "--radius 13", "--radius 0 (estimated 13.1) --radius-max 20": the options
// the range came from.
std::string radius_options(const TrackingTally& t, const mrt_params& p) {
  std::string s = "--radius " + number_text(p.radius_px);
  if (p.radius_px == 0 && t.tracked_radius_px > 0) s += " (estimated " + px(t.tracked_radius_px) + ")";
  if (p.radius_min_px > 0) s += " --radius-min " + number_text(p.radius_min_px);
  if (p.radius_max_px > 0) s += " --radius-max " + number_text(p.radius_max_px);
  return s;
}

// The options that would take in the middle 80 % of radii lo..hi around
// their median: --radius alone when its default range covers them and no
// range was given, else with the range spelt out.
std::string radius_suggestion(double lo, double median, double hi, const mrt_params& p) {
  const double r = std::clamp(std::round(median), double(MRT_RADIUS_MIN_PX), double(MRT_RADIUS_MAX_PX));
  std::string s = "--radius " + number_text(r);
  const double dlo = MRT_RADIUS_RANGE_LOW * r, dhi = MRT_RADIUS_RANGE_HIGH * r;
  if (p.radius_min_px > 0 || p.radius_max_px > 0 || lo < dlo || hi > dhi) {
    // Whole pixels outward, but 1.2 x 15 stays 18 though the float factor is 1.2000000477.
    constexpr double kSlack = 1e-3;
    const double a = std::max(double(MRT_RADIUS_MIN_PX), std::floor(std::min(lo, dlo) + kSlack));
    const double b = std::min(double(MRT_RADIUS_MAX_PX), std::ceil(std::max(hi, dhi) - kSlack));
    s += " --radius-min " + number_text(a) + " --radius-max " + number_text(b);
  }
  // The library refuses radii below 8 px on the 2x downscaled frame.
  if (p.downscale && r < 8) s += " --no-downscale";
  return s;
}

std::string radius_cause(const TrackingTally& t, const mrt_params& p) {
  const RadiusHistogram& h = t.rejected_radii[MRT_REJECT_RADIUS];
  std::string s = "most rings were rejected as \"" + std::string(reason_name(MRT_REJECT_RADIUS)) + "\"";
  if (h.count() == 0) return s + ": check --radius";
  const double lo = h.quantile(0.1), median = h.quantile(0.5), hi = h.quantile(0.9);
  const double r = p.radius_px > 0 ? p.radius_px : t.tracked_radius_px;
  const double range_lo = p.radius_min_px > 0 ? p.radius_min_px : MRT_RADIUS_RANGE_LOW * r;
  const double range_hi = p.radius_max_px > 0 ? p.radius_max_px : MRT_RADIUS_RANGE_HIGH * r;
  // One value when they all agree to a tenth of a pixel, as on rendered frames.
  const std::string radii =
      px(lo) == px(hi) ? px(median) + " px" : px(lo) + ".." + px(hi) + " px (median " + px(median) + ")";
  return s + ": fitted radii " + radii + " against the range " +
         px(range_lo) + ".." + px(range_hi) + " px from " + radius_options(t, p) + ": try " +
         radius_suggestion(lo, median, hi, p);
}

// The most frequent reason among those `wanted` accepts; -1 when none occurred.
template <class Pred>
int dominant_reason(const TrackingTally& t, Pred wanted) {
  int best = -1;
  for (int i = 0; i < MRT_REJECT_REASONS; ++i)
    if (wanted(i) && t.rejected[i] > 0 && (best < 0 || t.rejected[i] > t.rejected[best])) best = i;
  return best;
}

}  // namespace

std::string likely_cause(const TrackingTally& t, const mrt_params& p) {
  if (t.frames == 0) return "";
  uint64_t rings = 0;  // clusters with a ring-like shape that failed later
  for (int i = 0; i < MRT_REJECT_REASONS; ++i)
    if (marker_like(i)) rings += t.rejected[i];
  const bool mostly_empty = t.frames_without_robots * 2 > t.frames;
  if (!mostly_empty && rings <= t.robots) return "";

  // Frames waiting for a radius estimate were not tracked, so they count nothing.
  if (t.frames_radius_unknown * 2 > t.frames)
    return "--radius 0 found no rings to estimate the radius from in " + std::to_string(t.frames_radius_unknown) +
           " of " + std::to_string(t.frames) + " frames: " + check_colours(p) + ", or give --radius";
  if (const int reason = dominant_reason(t, marker_like); reason >= 0) {
    if (reason == MRT_REJECT_RADIUS) return radius_cause(t, p);
    return "most rings were rejected as \"" + std::string(reason_name(reason)) + "\" (" +
           std::to_string(t.rejected[reason]) + " of " + std::to_string(rings) + "): " + meaning(reason);
  }
  if (t.candidates == 0) return "no ring-coloured circles were found: " + check_colours(p);
  const int reason = dominant_reason(t, [](int) { return true; });
  if (reason == MRT_REJECT_NO_RING)
    return std::to_string(t.rejected[reason]) + " clusters of the ring colour, but no ring edge around them: " +
           check_colours(p);
  if (reason == MRT_REJECT_RING_OUTSIDE) return "the rings found lie mostly outside the frame";
  if (reason >= 0)
    return "most clusters were rejected as \"" + std::string(reason_name(reason)) + "\" (" +
           std::to_string(t.rejected[reason]) + " of " + std::to_string(t.rejected_total()) + ")";
  return "";
}

}  // namespace mrt::replay
