#include "decode/mosaic_source.hpp"

#include <algorithm>
#include <cstring>

namespace mrt {
namespace decode {

namespace {

// reflect-101: -1 -> 1, n -> n-2. Iterated for crops far outside small
// frames, so any integer maps into [0, n).
int reflect101(int v, int n) {
  if (n == 1) return 0;
  const int period = 2 * (n - 1);
  v %= period;
  if (v < 0) v += period;
  return v < n ? v : period - v;
}

}  // namespace

MosaicSource::MosaicSource(const uint8_t* data, int width, int height, size_t stride) {
  if (!data || width <= 0 || height <= 0 || stride < static_cast<size_t>(width)) return;
  tiles_[0] = data;
  stride_ = stride;
  width_ = width;
  height_ = height;
}

MosaicSource::MosaicSource(const uint8_t* const tiles[4], int width, int height,
                           size_t tile_stride) {
  if (!tiles || width <= 0 || height <= 0 || ((width | height) & 1) ||
      tile_stride < static_cast<size_t>(width / 2))
    return;
  for (int i = 0; i < 4; ++i) {
    if (!tiles[i]) return;
  }
  for (int i = 0; i < 4; ++i) tiles_[i] = tiles[i];
  stride_ = tile_stride;
  width_ = width;
  height_ = height;
  tiled_ = true;
}


void MosaicSource::copy_crop(int x0, int y0, int w, int h, Image& out) const {
  w = std::max(w, 0);
  h = std::max(h, 0);
  out.create(h, w, kGray8);
  if (empty()) {
    out.setTo(0);
    return;
  }
  // Columns [in0, in1) of the crop lie inside the frame; they are copied in
  // runs that never cross a tile seam (row_run's, the same on every row),
  // the rest pixel by pixel.
  const int in0 = std::clamp(-x0, 0, w);
  const int in1 = std::clamp(width_ - x0, in0, w);
  int first_run = 0;
  if (in1 > in0) row_run(0, x0 + in0, first_run);
  const int seam = std::min(in1, in0 + first_run);
  for (int r = 0; r < h; ++r) {
    const int y = reflect101(y0 + r, height_);
    uint8_t* dst = out.ptr<uint8_t>(r);
    for (int c = 0; c < in0; ++c) dst[c] = at(reflect101(x0 + c, width_), y);
    if (seam > in0) std::memcpy(dst + in0, row_ptr(y, x0 + in0), seam - in0);
    if (in1 > seam) std::memcpy(dst + seam, row_ptr(y, x0 + seam), in1 - seam);
    for (int c = in1; c < w; ++c) dst[c] = at(reflect101(x0 + c, width_), y);
  }
}

mrt_bayer bayer_at(mrt_bayer frame, int x0, int y0) {
  // Patterns as the colours of the 2x2 block: 0 = R, 1 = G, 2 = B.
  static const int kLayout[4][4] = {{1, 0, 2, 1}, {0, 1, 1, 2}, {2, 1, 1, 0}, {1, 2, 0, 1}};
  const int f = std::clamp(static_cast<int>(frame), 0, 3);
  const int sx = x0 & 1, sy = y0 & 1;
  int shifted[4];
  for (int i = 0; i < 4; ++i) {
    const int r = (i >> 1) ^ sy, c = (i & 1) ^ sx;
    shifted[i] = kLayout[f][r * 2 + c];
  }
  for (int p = 0; p < 4; ++p) {
    if (std::equal(shifted, shifted + 4, kLayout[p])) return static_cast<mrt_bayer>(p);
  }
  return frame;
}

}  // namespace decode
}  // namespace mrt
