#include "decode/pose_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "decode/barcode_reader.hpp"
#include "decode/disc_pixels.hpp"
#include "decode/heading_fit.hpp"
#include "decode/ring_fit.hpp"

namespace mrt {
namespace decode {

namespace {

// Per-thread scratch: decode_pose runs once per robot per frame.
struct Scratch {
  cv::Mat raw, ringness;
  DiscPixels disc;
};

Scratch& scratch() {
  static thread_local Scratch s;
  return s;
}

bool reject(DecodeDiagnostics* diag, const char* why) {
  if (diag) diag->reject = why;
  return false;
}

int floor_even(double v) {
  const int i = static_cast<int>(std::floor(v));
  return i - (i & 1);
}

}  // namespace

bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out) {
  return decode_pose(src, cfg, cluster, out, nullptr);
}

bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out, DecodeDiagnostics* diag) {
  const double R = cfg.radius_px;
  if (src.empty()) return reject(diag, "empty source");
  if (!(R >= 3 && R <= 500)) return reject(diag, "radius out of range");
  // Read as an int: loading an out-of-range value as the enum is undefined.
  int bayer = 0;
  static_assert(sizeof bayer == sizeof cfg.bayer, "mrt_bayer is int-sized");
  std::memcpy(&bayer, &cfg.bayer, sizeof bayer);
  if (bayer < MRT_BAYER_GRBG || bayer > MRT_BAYER_GBRG) return reject(diag, "unknown Bayer pattern");
  if (!std::isfinite(cluster.x) || !std::isfinite(cluster.y)) return reject(diag, "non-finite centre");
  if (cluster.color < 0 || cluster.color >= std::clamp(cfg.num_colors, 1, 2))
    return reject(diag, "colour not configured");
  if (cluster.x < -R || cluster.y < -R || cluster.x > src.width() - 1 + R ||
      cluster.y > src.height() - 1 + R)
    return reject(diag, "centre outside the frame");

  // Even crop origin: the crop has the frame's Bayer pattern.
  Scratch& s = scratch();
  const int half = static_cast<int>(std::ceil(1.85 * R)) + 3;
  const int x0 = floor_even(cluster.x - half), y0 = floor_even(cluster.y - half);
  const int size = 2 * half + 2;
  src.copy_crop(x0, y0, size, size, s.raw);
  const cv::Rect valid = cv::Rect(-x0, -y0, src.width(), src.height()) & cv::Rect(0, 0, size, size);
  // Ringness straight from the mosaic: the values of OpenCV's bilinear
  // demosaic, without the BGR crop. First only around the start, which is
  // all the narrow ring passes read when the start is good (it mostly is);
  // the whole crop for the wide search otherwise.
  const double sx = cluster.x - x0, sy = cluster.y - y0;
  const cv::Rect near = near_ring_box(sx, sy, R);
  ringness_from_mosaic(s.raw, cfg.bayer, cluster.color, s.ringness, &near);

  // Demosaiced values on the crop's outer pixel are extrapolated: keep off it.
  const cv::Rect inner = valid & cv::Rect(1, 1, size - 2, size - 2);
  RingFit ring = fit_ring(s.ringness, inner & near, R, sx, sy, false);
  if (ring.needs_wide) {
    ringness_from_mosaic(s.raw, cfg.bayer, cluster.color, s.ringness);
    ring = fit_ring(s.ringness, inner, R, sx, sy, true);
  }
  if (diag) {
    diag->ring_level = ring.level;
    diag->ring_residual = ring.residual;
    diag->r_inner = ring.r_inner;
    diag->r_outer = ring.r_outer;
    diag->interior = ring.interior;
    diag->rays_visible = ring.rays_visible;
    diag->rays_good = ring.rays_good;
  }
  if (!ring.ok) return reject(diag, "no ring");
  // Ring colour against the channel noise: real rings reach ~150 of 255.
  if (ring.level < 30) return reject(diag, "ring too faint");
  if (ring.rays_visible < ring.rays_total * 3 / 8) return reject(diag, "ring mostly outside the frame");
  if (ring.rays_good < ring.rays_visible * 6 / 10) return reject(diag, "too few ring edges");
  // Blur moves the half-level crossings apart by about its width in px but
  // leaves their mid-point on the ring's mid radius 0.92 R.
  if (ring.r_outer > 0) {
    const double mid = 0.5 * (ring.r_inner + ring.r_outer), width = ring.r_outer - ring.r_inner;
    if (mid < 0.85 * R || mid > 0.99 * R) return reject(diag, "ring radius off");
    if (width < 0.05 * R || width > 0.2 * R + 2.5) return reject(diag, "ring width off");
    // How far blur widened the 0.16 R ring, in barcode cells (0.2 R): past
    // ~0.9 cells neighbouring cells blend and IDs come out wrong (measured
    // on rendered markers of R = 7..17 px and blur 0.5..1.2 px), so such a
    // marker is better reported as unreadable than as another robot.
    if ((width - 0.16 * R) / (0.2 * R) > 0.9) return reject(diag, "too blurred for its size");
  } else if (ring.r_inner < 0.72 * R - 1.0 || ring.r_inner > 0.95 * R) {
    return reject(diag, "inner radius off");
  }
  if (ring.residual > 0.06 * R + 0.2) return reject(diag, "ring not circular");
  if (ring.interior > 0.25) return reject(diag, "disc not neutral");

  collect_disc_pixels(s.raw, valid, ring.cx, ring.cy, 0.78 * R, s.disc);
  if (diag) {
    diag->black = s.disc.black;
    diag->white = s.disc.white;
  }
  if (s.disc.count < 16 || s.disc.white - s.disc.black < 40)
    return reject(diag, "no black/white contrast in the disc");
  const HeadingFit head = fit_heading(s.disc, R);
  if (diag) diag->pentagon_score = head.score;
  if (!head.ok || head.score < 0.45) return reject(diag, "no pentagon");

  const MarkerLevels levels = measure_levels(s.disc, R, head.heading);
  BarcodeRead code = read_barcode(s.disc, R, head.heading, levels);
  if (!code.ok) return reject(diag, "barcode unreadable");
  // The whole marker pins the heading better than the pentagon alone; a
  // cell read differently at the better heading is read again.
  HeadingFit fine = refine_heading(s.disc, R, head.heading, code.id);
  if (fine.ok) {
    const BarcodeRead again = read_barcode(s.disc, R, fine.heading, levels);
    if (again.ok && again.id != code.id) {
      const HeadingFit other = refine_heading(s.disc, R, fine.heading, again.id);
      if (other.ok && other.score > fine.score) fine = other;
      code = read_barcode(s.disc, R, fine.heading, levels);
      if (!code.ok) return reject(diag, "barcode unreadable");
    } else if (again.ok) {
      code = again;
    }
  } else {
    fine = head;
  }
  if (diag) {
    diag->id_margin = code.margin;
    diag->marker_score = fine.score;
  }
  if (fine.score < 0.5) return reject(diag, "marker model does not fit");
  const double ncc = marker_correlation(s.disc, R, fine.heading, code.id);
  if (diag) diag->correlation = ncc;
  // Clean markers correlate at >= 0.95 with their model even in noise and
  // blur; anything that got this far without being one does not.
  if (ncc < 0.75) return reject(diag, "marker model does not correlate");

  out.x = static_cast<float>(ring.cx + x0);
  out.y = static_cast<float>(ring.cy + y0);
  out.heading = static_cast<float>(fine.heading);
  out.color = cluster.color == 1 ? MRT_COLOR_BLUE : MRT_COLOR_RED;
  out.id = code.id + (cluster.color == 1 ? 64 : 0);
  const double ring_q = static_cast<double>(ring.rays_good) / std::max(1, ring.rays_visible) *
                        std::exp(-std::pow(ring.residual / (0.03 * R + 0.1), 2));
  const double model_q = std::clamp((ncc - 0.5) / 0.5, 0.0, 1.0);
  const double id_q = std::clamp(code.margin / 0.25, 0.0, 1.0);
  out.confidence = static_cast<float>(std::clamp(ring_q * model_q * (0.5 + 0.5 * id_q), 0.0, 1.0));
  if (diag) diag->reject = "";
  return true;
}

}  // namespace decode
}  // namespace mrt
