// Plain host versions of the mrt kernels, written from the definitions in
// shared/REFERENCE.md and the kernel contracts, not from the kernel code:
// straightforward loops, so that a disagreement points at the kernel.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::reference {

struct Rgb {
  int r, g, b;
};

struct Hsv {
  int h, s, v;  // OpenCV 8-bit: h 0..179, s and v 0..255
};

struct Offset {
  int dx, dy;
};

struct Candidate {
  int x, y, score, color;
  bool operator==(const Candidate &o) const {
    return x == o.x && y == o.y && score == o.score && color == o.color;
  }
  bool operator<(const Candidate &o) const;
};

// 'R', 'G' or 'B' at (x, y) of the pattern (coordinates may be negative).
char bayer_color(mrt_bayer bayer, int x, int y);

// Bilinear debayer of the whole frame: each missing channel is the rounded
// mean of the samples of that colour in the 3x3 window, with the frame
// mirrored reflect-101 at its borders. Row-major, width x height.
std::vector<Rgb> debayer(const std::vector<uint8_t> &mosaic, int stride, int width, int height,
                         mrt_bayer bayer);

Hsv rgb_to_hsv(Rgb c);
bool in_range(Hsv hsv, const mrt_hsv_range &range);

// White balance gains per region: a cols x rows grid of region_width x
// region_height px regions (the last column and row reach to the frame's
// edge), each with R, G, B gains in 1/256 (256 = 1).
struct RegionGains {
  int cols = 1, rows = 1, region_width = 1, region_height = 1;
  std::vector<std::array<int, 3>> gains;  // row-major
};

// A debayered colour of pixel (x, y) balanced by its region's gains: each
// channel times its gain, rounded half up, clipped at 255.
Rgb balance(Rgb c, const RegionGains &gains, int x, int y);

// Colour mask at every step-th site: bit c set when colour c is in range,
// of the debayered colour balanced by `gains` where given.
// (width / step) x (height / step).
std::vector<uint8_t> segment(const std::vector<uint8_t> &mosaic, int stride, int width, int height,
                             mrt_bayer bayer, int step, const mrt_hsv_range ranges[2],
                             int num_colors, const RegionGains *gains = nullptr);

// Edge bits of the 1/8-normalised 3x3 Sobel of each mask bit (as 0/255),
// borders clamped.
std::vector<uint8_t> sobel(const std::vector<uint8_t> &mask, int width, int height, int threshold,
                           bool exact);

// Circle scanning window: num_colors planes of width x height counts.
std::vector<uint8_t> csw(const std::vector<uint8_t> &edges, int width, int height,
                         const std::vector<Offset> &offsets, int num_colors);

// Circular Hough transform by voting: every edge pixel adds one vote at
// pixel - offset. Same layout as csw().
std::vector<uint8_t> cht(const std::vector<uint8_t> &edges, int width, int height,
                         const std::vector<Offset> &offsets, int num_colors);

// Every (x, y, colour) whose score is >= threshold, sorted.
std::vector<Candidate> compact(const std::vector<uint8_t> &scores, int width, int height,
                               int num_colors, int threshold);

// The block map of an image (kernels/prelude.cl): one byte per block of
// block_w x block_h pixels, row-major, 1 where a pixel of the block is set.
std::vector<uint8_t> block_map(const std::vector<uint8_t> &image, int width, int height, int block_w,
                               int block_h);

}  // namespace mrt::reference
