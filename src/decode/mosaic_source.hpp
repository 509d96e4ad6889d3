// Read-only view of one arena frame's full-resolution Bayer mosaic, held
// either as one buffer or as the four 2x2 camera tiles it was built from, so
// the decoder never needs the tiles merged into a frame copy.
#ifndef MRT_DECODE_MOSAIC_SOURCE_HPP
#define MRT_DECODE_MOSAIC_SOURCE_HPP

#include <cstddef>
#include <cstdint>

#include "decode/image.hpp"

#include "mrt/mrt.h"

namespace mrt {
namespace decode {

class MosaicSource {
 public:
  // An empty source (width() == 0); copy_crop on it gives an all-zero crop.
  MosaicSource() = default;
  // One frame of height rows of `stride` bytes.
  MosaicSource(const uint8_t* data, int width, int height, size_t stride);
  // Four tiles, 0 TL, 1 TR, 2 BL, 3 BR, each width/2 x height/2 with
  // `tile_stride` bytes per row. width and height must be even.
  MosaicSource(const uint8_t* const tiles[4], int width, int height, size_t tile_stride);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ <= 0 || height_ <= 0; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  // The pixel at (x, y), which must lie inside the frame (inline: the white
  // balance statistics read thousands a frame).
  uint8_t at(int x, int y) const { return *row_ptr(y, x); }

  // Pointer to pixel (x, y), inside the frame, and in `run` how many pixels
  // from x on lie in one buffer: to the frame's right edge, or in tiled mode
  // to the tile's.
  const uint8_t* row_run(int y, int x, int& run) const {
    run = (tiled_ && x < width_ / 2 ? width_ / 2 : width_) - x;
    return row_ptr(y, x);
  }

  // Fills `out` (kGray8, h x w) with the frame from (x0, y0). Pixels outside
  // the frame are mirrored reflect-101, which keeps the Bayer parity, so a
  // crop with even (x0, y0) always has the frame's pattern.
  void copy_crop(int x0, int y0, int w, int h, Image& out) const;

 private:
  // Pointer to pixel (x, y); in tiled mode the row continues only up to the
  // tile's right edge.
  const uint8_t* row_ptr(int y, int x) const {
    if (!tiled_) return tiles_[0] + static_cast<size_t>(y) * stride_ + x;
    const int hw = width_ / 2, hh = height_ / 2;
    const int t = (y >= hh ? 2 : 0) + (x >= hw ? 1 : 0);
    return tiles_[t] + static_cast<size_t>(y - (y >= hh ? hh : 0)) * stride_ + (x - (x >= hw ? hw : 0));
  }

  const uint8_t* tiles_[4] = {nullptr, nullptr, nullptr, nullptr};
  size_t stride_ = 0;
  int width_ = 0;
  int height_ = 0;
  bool tiled_ = false;
};

// The pattern of a crop whose top-left pixel is (x0, y0) of a frame whose
// top-left pixel has pattern `frame`: an odd offset swaps columns/rows.
mrt_bayer bayer_at(mrt_bayer frame, int x0, int y0);

}  // namespace decode
}  // namespace mrt

#endif
