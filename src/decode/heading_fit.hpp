// Heading from the pentagon: the rotation of a soft-edged pentagon template
// that best matches the darkness of the disc pixels (barcode masked out).
#ifndef MRT_DECODE_HEADING_FIT_HPP
#define MRT_DECODE_HEADING_FIT_HPP

#include "decode/disc_pixels.hpp"

namespace mrt {
namespace decode {

struct HeadingFit {
  double heading = 0;  // radians, (-pi, pi]
  double score = 0;    // normalised match, ~1 for a clean marker, <= 0 for no pentagon
  bool ok = false;
};

// `px` around the ring centre, `radius` = R in px.
HeadingFit fit_heading(const DiscPixels& px, double radius);

// Mean template match at `heading` (the quantity fit_heading maximises).
double pentagon_match(const DiscPixels& px, double radius, double heading, int pixel_step = 1);

}  // namespace decode
}  // namespace mrt

#endif
