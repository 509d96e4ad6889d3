// Reads the 2 x 3 barcode at a known pose, against black and white levels
// measured on this marker's own pentagon and white disc.
#ifndef MRT_DECODE_BARCODE_READER_HPP
#define MRT_DECODE_BARCODE_READER_HPP

#include "decode/disc_pixels.hpp"

namespace mrt {
namespace decode {

struct BarcodeRead {
  int id = -1;            // 0..63
  double margin = 0;      // min over cells of |x - 0.5|, 0..0.5
  double black = 0, white = 0;  // local levels used
  double darkness[6] = {0, 0, 0, 0, 0, 0};  // fitted x per cell: ~1 black, ~0 white
  bool ok = false;
};

struct MarkerLevels {
  double black = 0, white = 0;
  bool ok = false;
};

// Black and white levels of this marker at a known pose: the pentagon's
// core is known black; the disc between the pentagon, the barcode block and
// the ring is known white. They barely move with a degree of heading, so
// one measurement serves every read of the marker.
MarkerLevels measure_levels(const DiscPixels& px, double radius, double heading);

// `px` around the ring centre, `radius` = R in px, `heading` in radians.
BarcodeRead read_barcode(const DiscPixels& px, double radius, double heading,
                         const MarkerLevels& levels);

}  // namespace decode
}  // namespace mrt

#endif
