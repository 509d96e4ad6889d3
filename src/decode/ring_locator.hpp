// Finds one marker's ring around a detector centre: ray passes over the
// ringness image (ring_rays), their robust ellipse fit (ring_fit), the
// ring's size, shape and blur. The ring may have any radius in the range
// the tracker was given: the passes follow the size they find.
#ifndef MRT_DECODE_RING_LOCATOR_HPP
#define MRT_DECODE_RING_LOCATOR_HPP

#include <cstdint>

#include "decode/image.hpp"

#include "decode/blur_model.hpp"
#include "decode/marker_frame.hpp"
#include "decode/ring_fit.hpp"

namespace mrt {
namespace decode {

// Ring radii to look for, px (outer edge R of the printed ring).
struct RadiusRange {
  double nominal = 13, min = 10.4, max = 15.6;
};

struct RingFit {
  MarkerFrame frame;                // centre, size and shape (crop px)
  RingEllipses ellipses;            // the two edges as fitted
  double r_inner = 0, r_outer = 0;  // mean half-peak radii of the edges, px (0: none fitted)
  double radius = 0;                // fitted R, px
  double residual = 0;              // RMS of the inlier edge points, px
  double level = 0;                 // typical ring ringness
  double interior = 0;              // mean ringness well inside the disc / level
  int rays_visible = 0;             // rays that stay in the crop up to the ring
  int rays_good = 0;                // visible rays that gave an inlier inner edge
  int rays_total = 0;
  BlurEstimate blur;
  // Rays of the final pass that stayed in the frame but found no inlier
  // edge of the ring: where something lies across it (bit k: ray k).
  uint64_t broken_rays = 0;
  bool ok = false;                  // a consistent ring was found
  bool needs_wide = false;          // (wide_search = false) more than near_ring_box is needed
};

// The pixels the first narrow pass from (cx, cy) reads.
Rect near_ring_box(double cx, double cy, const RadiusRange& radii);

// `ringness` is ringness_from_mosaic's (kQuad8); `valid` is the rectangle
// of it that holds frame pixels; (cx, cy) the detector's centre in crop
// pixels. With wide_search = false only a narrow pass at the nominal radius
// from (cx, cy) runs, and needs_wide is set when the ring is off the start
// or of another size, which needs the ringness of the whole crop.
RingFit fit_ring(const Image& ringness, const Rect& valid, const RadiusRange& radii, double cx, double cy,
                 bool wide_search);

}  // namespace decode
}  // namespace mrt

#endif
