// Reads the 2 x 3 barcode at a known pose, against black and white levels
// measured on this marker's own pentagon and white disc.
#ifndef MRT_DECODE_BARCODE_READER_HPP
#define MRT_DECODE_BARCODE_READER_HPP

#include <opencv2/core.hpp>

#include "decode/disc_pixels.hpp"

namespace mrt {
namespace decode {

struct BarcodeRead {
  int id = -1;            // 0..63
  double margin = 0;      // min over cells of |darkness - 0.5|, 0..0.5
  double black = 0, white = 0;  // local levels used
  double darkness[6] = {0, 0, 0, 0, 0, 0};
  bool ok = false;
};

// `raw` is the mosaic crop the pixels came from; (cx, cy) the ring centre in
// crop pixels.
BarcodeRead read_barcode(const cv::Mat& raw, const DiscPixels& px, double radius, double cx,
                         double cy, double heading);

}  // namespace decode
}  // namespace mrt

#endif
