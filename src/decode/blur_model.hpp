// How blurred one marker is, measured on its own ring: the ring's width
// along each ray, against the width the marker prints (0.16 R), gives the
// blur across the ring in that direction. Defocus widens the ring evenly;
// motion widens it most along the direction of travel.
#ifndef MRT_DECODE_BLUR_MODEL_HPP
#define MRT_DECODE_BLUR_MODEL_HPP

#include "decode/ring_fit.hpp"
#include "decode/ring_rays.hpp"

namespace mrt {
namespace decode {

// The point spread of the raw mosaic around one marker: a Gaussian of
// `sigma` (defocus, the lens), smeared by a box of `motion` px along
// (motion_dx, motion_dy) (the robot moved during the exposure).
struct BlurEstimate {
  double sigma = 0;                      // px
  double motion = 0;                     // px, 0 when the ring shows none
  double motion_dx = 1, motion_dy = 0;   // unit direction (image px)
  double ring_sigma = 0;                 // mean blur across the ring in the ringness image, px
  int rays = 0;                          // rays that measured a width
  bool ok = false;
};

// The width at half maximum of a box of width 1 blurred by a Gaussian of
// sigma t (in units of the box width), and its inverse (t = 0 for widths
// at or below 1).
double box_gauss_fwhm(double t);
double box_gauss_sigma_for_fwhm(double fwhm);

// From the rays of the ring's final pass and the fitted ellipses (edge
// points that were inliers on both edges of a ray count). `radius` is the
// ring's fitted outer radius R, px.
BlurEstimate estimate_blur(const RayScan& scan, const RingEllipses& ellipses, double radius);

}  // namespace decode
}  // namespace mrt

#endif
