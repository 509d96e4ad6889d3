// Binary PGM (P5, 8-bit) read/write: the on-disk form of raw Bayer frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrt::tools {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major, stride == width
};

// Largest side accepted: a corrupt header must not make us allocate gigabytes.
constexpr int kMaxPgmSide = 32768;

// Reads a binary P5 file with maxval 255 (comments allowed in the header).
// On failure returns false, leaves `out` untouched and explains in `error`.
bool read_pgm(const std::string& path, GrayImage& out, std::string& error);

// Writes `h` rows of `w` bytes taken every `stride` bytes from `data`. Writes
// to a temporary file in the same folder and renames it, so a reader never
// sees a partial file under the final name.
bool write_pgm(const std::string& path, const uint8_t* data, int w, int h, size_t stride,
               std::string& error);

}  // namespace mrt::tools
