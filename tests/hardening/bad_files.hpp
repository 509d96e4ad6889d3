// Hostile image files for the reader and replay tables: PGM headers that
// lie, and PNGs whose header chunk is rewritten (with a valid CRC, so libpng
// reaches the size checks instead of stopping at the checksum).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace hardening {

inline std::string pgm(int w, int h, int maxval, size_t data_bytes, uint8_t fill = 90) {
  return "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n" + std::to_string(maxval) + "\n" +
         std::string(data_bytes, static_cast<char>(fill));
}

inline uint32_t crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xffffffffu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

// A real PNG of `img` (8 or 16 bit, 1 or 3 channels).
inline std::string png_of(const cv::Mat& img) {
  std::vector<uint8_t> buf;
  cv::imencode(".png", img, buf);
  return std::string(buf.begin(), buf.end());
}

// A small valid 8-bit grey PNG whose IHDR now claims w x h (raw 32-bit
// big-endian values, so "negative" sizes can be written too).
inline std::string png_claiming(uint32_t w, uint32_t h) {
  std::string s = png_of(cv::Mat(64, 64, CV_8UC1, cv::Scalar(90)));
  // Signature (8), IHDR length (4), "IHDR" (4), then width and height.
  auto put = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  };
  put(16, w);
  put(20, h);
  put(29, crc32(reinterpret_cast<const uint8_t*>(s.data()) + 12, 17));
  return s;
}

}  // namespace hardening
