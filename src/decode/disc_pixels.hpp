// The raw mosaic pixels inside a marker's white disc, in the marker's fitted
// frame. Inside the ring the marker is neutral (black or white), so the raw
// mosaic is a full-resolution grey image there once each Bayer site's gain
// is divided out: no demosaic, no colour interpolation, and a camera's white
// balance drops out.
#ifndef MRT_DECODE_DISC_PIXELS_HPP
#define MRT_DECODE_DISC_PIXELS_HPP

#include <cstdint>
#include <vector>

#include "decode/image.hpp"

#include "decode/marker_frame.hpp"

namespace mrt {
namespace decode {

// A multiple of every SIMD width the loops over the pixels use (4 and 8).
constexpr size_t kPad = 8;

// Pixels are kept in order of their distance from the centre, in buckets
// of 1 / kBucketsPerPx px.
constexpr double kBucketsPerPx = 4.0;

struct DiscPixels {
  // Offset from the centre in the marker's fitted frame (px), value on the
  // common levels, weight (1, or 0 for the padding that makes the size a
  // multiple of kPad for SIMD loops).
  std::vector<float> dx, dy, value, weight;
  std::vector<float> site;          // Bayer site of the pixel, 0..3 (row parity * 2 + column parity)
  std::vector<float> at_top;        // 1 where the raw value is at the sensor's top (254, 255): clipped
  std::vector<int> crop_index;      // y * crop width + x of the pixel in the crop it came from
  size_t count = 0;                 // real pixels
  double black = 0, white = 0;      // robust common levels over the whole disc
  int clipped = 0;                  // pixels at the sensor's top (254, 255)
  // The white clips (overexposure, or one channel's gain): the clipped
  // pixels are this marker's white. Otherwise they are glints.
  bool white_clips = false;
  double noise = 0;                 // the pixels' noise sigma, levels (from same-site neighbours)
  // Where the disc crosses a camera edge (RegionSplit): each pixel's side,
  // 0..3 (empty otherwise).
  std::vector<uint8_t> side;
  std::vector<size_t> bucket_end;   // pixels [0, bucket_end[b]) lie within (b + 1) / kBucketsPerPx px

  // How many of the first pixels lie within r px (to the bucket: at most
  // 1 / kBucketsPerPx px beyond r).
  size_t within(double r) const;
};

// Where a crop's pixels change camera: the first crop column of the
// region to the right and the first crop row of the region below (-1: the
// crop holds no such edge). Cameras on either side may differ in exposure
// and white balance, so the pixels of a disc across the edge carry their
// side, and a read measures each side's levels against the marker model.
struct RegionSplit {
  int x = -1, y = -1;
  // What each side's values at each Bayer site are divided by once
  // balanced (side as group_of): 1 until a read of the marker measured
  // them (BarcodeRead::side_scale).
  float level[4][4] = {{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}};
  bool any() const { return x >= 0 || y >= 0; }
  // 0..3: right of x adds 1, below y adds 2.
  int group_of(int cx, int cy) const { return (x >= 0 && cx >= x ? 1 : 0) | (y >= 0 && cy >= y ? 2 : 0); }
};

// Pixels of `raw` (kGray8, even crop origin: pixel parity is Bayer site
// parity) within `max_r` px of the ring centre in `frame`'s normalised
// coordinates and inside `valid`, each Bayer site's values divided by its
// gain (measured within `core_r` px, where no blurred ring colour reaches),
// with percentile black / white levels (the pentagon covers about a
// quarter of the disc, white well over half). Where the disc crosses a
// camera edge of `split`, each pixel's side is kept, and each side's values
// are divided by split.level.
void collect_disc_pixels(const Image& raw, const Rect& valid, const MarkerFrame& frame, double max_r,
                         double core_r, DiscPixels& out, const RegionSplit& split = RegionSplit{});

// Every `step`-th real pixel of `in`, padded again (no radius order).
void subsample(const DiscPixels& in, int step, DiscPixels& out);

}  // namespace decode
}  // namespace mrt

#endif
