// The raw mosaic pixels inside a marker's white disc. Inside the ring the
// marker is neutral (black or white), so the raw mosaic is a full-resolution
// grey image there: no demosaic, no colour interpolation error.
#ifndef MRT_DECODE_DISC_PIXELS_HPP
#define MRT_DECODE_DISC_PIXELS_HPP

#include <vector>

#include <opencv2/core.hpp>

namespace mrt {
namespace decode {

// A multiple of every SIMD width the loops over the pixels use (4 and 8).
constexpr size_t kPad = 8;

struct DiscPixels {
  // Offset from the centre (px), raw value, weight (1, or 0 for the padding
  // that makes the size a multiple of kPad for SIMD loops).
  std::vector<float> dx, dy, value, weight;
  size_t count = 0;  // real pixels
  double black = 0, white = 0;       // robust levels over the whole disc
};

// Pixels of `raw` (CV_8UC1) within `max_r` px of (cx, cy) and inside
// `valid`, with percentile black/white levels (the pentagon covers about a
// quarter of the disc, white well over half).
void collect_disc_pixels(const cv::Mat& raw, const cv::Rect& valid, double cx, double cy,
                         double max_r, DiscPixels& out);

// Every `step`-th real pixel of `in`, padded again.
void subsample(const DiscPixels& in, int step, DiscPixels& out);

}  // namespace decode
}  // namespace mrt

#endif
