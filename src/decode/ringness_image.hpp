// The "ringness" channel the ring is found in: the ring colour minus the
// larger other channel, clipped at 0. The ring is a bright annulus there;
// white, black and grey (disc, pentagon, floor) are ~0.
#ifndef MRT_DECODE_RINGNESS_IMAGE_HPP
#define MRT_DECODE_RINGNESS_IMAGE_HPP

#include <cstdint>

#include "decode/image.hpp"

#include "mrt/mrt.h"

namespace mrt {
namespace decode {

// R - max(G, B) (colour 0, red) or B - max(R, G) (colour 1, blue),
// clipped at 0, straight from a raw mosaic crop (kGray8, `pattern` at its
// top-left pixel), as the 2 x 2 neighbourhoods bilinear sampling reads:
// kQuad8, whose pixel (x, y) holds the ringness of (x, y), (x + 1, y),
// (x, y + 1) and (x + 1, y + 1), in that order (0 beyond the crop), so that
// a sample reads one 32-bit word (ringness_quad). The ringness is equal
// to that of OpenCV's bilinear demosaic (opencv_ringness_image in
// decode/opencv_reference.hpp, the tests' reference) (cvtColor Bayer..2BGR) on
// every pixel but the crop's outer one, which is 0 (demosaiced values there
// are extrapolated; nothing reads them). No BGR image, no per-channel
// planes.
// With `roi`, the pixels inside it are computed, and those of its rows up
// to a few more columns (the loops' full steps); the others are left as
// they were: keep readers inside roi.
void ringness_from_mosaic(const Image& raw, mrt_bayer pattern, int color, Image& out,
                          const Rect* roi = nullptr);

// Pixel (x, y) of ringness_from_mosaic's image: its neighbourhood's four
// ringness values, (x, y) in the low byte.
inline uint32_t ringness_quad(const Image& quads, int x, int y) {
  return quads.ptr<uint32_t>(y)[x];
}
inline int ringness_at(const Image& quads, int x, int y) { return ringness_quad(quads, x, y) & 0xFF; }

}  // namespace decode
}  // namespace mrt

#endif
