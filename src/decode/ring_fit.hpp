// The robust fit of a ring's edge points: two concentric ellipses (the
// ring's inner and outer edge), each with its own mean radius and its own
// second harmonic, around one centre. The shared part of the harmonics is
// the ring's shape (an ellipse from lens distortion or tilt), their
// difference is how anisotropic blur (motion) widens the ring.
#ifndef MRT_DECODE_RING_FIT_HPP
#define MRT_DECODE_RING_FIT_HPP

#include <vector>

#include "decode/ring_rays.hpp"

namespace mrt {
namespace decode {

// Edge k's distance from the centre at angle t:
// radius[k] + cos2[k] cos 2t + sin2[k] sin 2t.
struct RingEllipses {
  double cx = 0, cy = 0;  // crop px
  double radius[2] = {0, 0}, cos2[2] = {0, 0}, sin2[2] = {0, 0};
  bool has[2] = {false, false};  // kind fitted (enough inliers)
  bool ok = false;

  double radius_at(int kind, double cos_t, double sin_t) const {
    const double c2 = cos_t * cos_t - sin_t * sin_t, s2 = 2 * cos_t * sin_t;
    return radius[kind] + cos2[kind] * c2 + sin2[kind] * s2;
  }
};

struct EdgeFitResult {
  RingEllipses ellipses;
  double residual_rms = 0;  // px, over the inliers
  int inliers[2] = {0, 0};
};

// Fits `points` (inlier flags are updated), rejecting outliers (a
// neighbour's ring, a distractor, demosaic fringes) in up to `max_rounds`
// rounds. `radius_hint` (px) scales the outlier threshold's cap;
// (origin_x, origin_y) is where the rays started.
EdgeFitResult fit_ring_edges(std::vector<RingEdgePoint>& points, double radius_hint, double origin_x,
                             double origin_y, int max_rounds);

}  // namespace decode
}  // namespace mrt

#endif
