// Heading by template matching: the rotation of a soft-edged marker model
// that best matches the darkness of the disc pixels. First the pentagon
// alone (barcode masked: its content is not known yet), then, once the ID is
// read, the whole marker, whose barcode cells add edges far from the centre.
#ifndef MRT_DECODE_HEADING_FIT_HPP
#define MRT_DECODE_HEADING_FIT_HPP

#include "decode/disc_pixels.hpp"

namespace mrt {
namespace decode {

struct HeadingFit {
  double heading = 0;  // radians, (-pi, pi]
  double score = 0;    // normalised match: ~1 for a clean marker, <= 0 without one
  bool ok = false;
};

// Coarse search over the full turn, then parabolic refinement, pentagon only.
HeadingFit fit_heading(const DiscPixels& px, double radius);

// Refines `heading` (within a few degrees) with the full model of marker `id`
// (0..63).
HeadingFit refine_heading(const DiscPixels& px, double radius, double heading, int id);

// Mean match at `heading`: pentagon only when id < 0, else the full marker.
double marker_match(const DiscPixels& px, double radius, double heading, int id);

// Normalised cross-correlation (-1..1) of the full model of marker `id` at
// `heading` with the disc pixels: the validity measure, independent of the
// black/white levels (a blank or uniformly grey disc scores ~0).
double marker_correlation(const DiscPixels& px, double radius, double heading, int id);

}  // namespace decode
}  // namespace mrt

#endif
