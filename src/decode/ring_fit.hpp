// Sub-pixel ring centre from a "ringness" image (ring colour minus the other
// channels: the ring is a bright annulus, white, black and grey floor are ~0).
#ifndef MRT_DECODE_RING_FIT_HPP
#define MRT_DECODE_RING_FIT_HPP

#include <opencv2/core.hpp>

#include "mrt/mrt.h"

namespace mrt {
namespace decode {

struct RingFit {
  double cx = 0, cy = 0;        // centre, crop pixels
  double r_inner = 0, r_outer = 0;  // fitted half-level radii, px
  double residual = 0;          // RMS of the inlier points, px
  double level = 0;             // typical ring ringness
  double interior = 0;          // mean ringness well inside the disc / level
  int rays_visible = 0;         // rays that stay in the frame up to the ring
  int rays_good = 0;            // visible rays that gave an inlier inner edge
  int rays_total = 0;
  bool ok = false;              // a consistent ring was found
  bool needs_wide = false;      // (wide_search = false) the start was too far off
};

// `ringness` is CV_32F; `valid` is the rectangle of it that holds frame
// pixels (rays stop at its border so mirrored pixels never count);
// (cx, cy) is the coarse centre in crop pixels, `radius` the outer ring
// radius R in px.
// With wide_search = false only the narrow passes from (cx, cy) run, and a
// fit that moves more than 0.2 R returns needs_wide instead of searching:
// those passes read only within near_ring_box(cx, cy, radius).
RingFit fit_ring(const cv::Mat& ringness, const cv::Rect& valid, double radius, double cx,
                 double cy, bool wide_search = true);

// The pixels the narrow passes from (cx, cy) may read.
cv::Rect near_ring_box(double cx, double cy, double radius);

// R - max(G, B) (colour 0, red) or B - max(R, G) (colour 1, blue) of a BGR
// crop, clipped at 0, as CV_32F.
void ringness_image(const cv::Mat& bgr, int color, cv::Mat& out);

// The same straight from a raw mosaic crop (CV_8UC1, `pattern` at its
// top-left pixel): equal to ringness_image of OpenCV's bilinear demosaic
// (cvtColor Bayer..2BGR) on every pixel but the crop's outer one, which is
// set to 0 (demosaiced values there are extrapolated; nothing reads them).
// No BGR image, no per-channel planes.
// With `roi`, only the pixels inside it are computed (the others are left
// as they were: keep readers inside roi).
void ringness_from_mosaic(const cv::Mat& raw, mrt_bayer pattern, int color, cv::Mat& out,
                          const cv::Rect* roi = nullptr);

}  // namespace decode
}  // namespace mrt

#endif
