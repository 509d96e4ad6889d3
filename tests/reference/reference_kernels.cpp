#include "reference_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <tuple>

namespace mrt::reference {

bool Candidate::operator<(const Candidate &o) const {
  return std::tie(color, y, x, score) < std::tie(o.color, o.y, o.x, o.score);
}

char bayer_color(mrt_bayer bayer, int x, int y) {
  static const char *const names[] = {"GRBG", "RGGB", "BGGR", "GBRG"};
  return names[bayer][2 * (y & 1) + (x & 1)];
}

static int reflect101(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

std::vector<Rgb> debayer(const std::vector<uint8_t> &mosaic, int stride, int width, int height,
                         mrt_bayer bayer) {
  std::vector<Rgb> out(static_cast<size_t>(width) * height);
  const char channels[3] = {'R', 'G', 'B'};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int value[3];
      for (int ch = 0; ch < 3; ++ch) {
        if (bayer_color(bayer, x, y) == channels[ch]) {
          value[ch] = mosaic[static_cast<size_t>(y) * stride + x];
          continue;
        }
        // Colours are taken at the unmirrored position: reflect-101 keeps
        // parity, so the mirrored sample has the same colour.
        int sum = 0, n = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (bayer_color(bayer, x + dx, y + dy) != channels[ch]) continue;
            int sx = reflect101(x + dx, width), sy = reflect101(y + dy, height);
            sum += mosaic[static_cast<size_t>(sy) * stride + sx];
            ++n;
          }
        }
        value[ch] = (sum + n / 2) / n;  // n is 2 or 4: round half up
      }
      out[static_cast<size_t>(y) * width + x] = {value[0], value[1], value[2]};
    }
  }
  return out;
}

Hsv rgb_to_hsv(Rgb c) {
  int v = std::max({c.r, c.g, c.b});
  int mn = std::min({c.r, c.g, c.b});
  int d = v - mn;
  // Exact halves are representable and the quotients are correctly rounded,
  // so floor(q + 0.5) rounds halves up exactly.
  int s = v == 0 ? 0 : static_cast<int>(std::floor(255.0 * d / v + 0.5));
  int h = 0;
  if (d > 0) {
    double deg;
    if (v == c.r)
      deg = 60.0 * (c.g - c.b) / d;
    else if (v == c.g)
      deg = 120.0 + 60.0 * (c.b - c.r) / d;
    else
      deg = 240.0 + 60.0 * (c.r - c.g) / d;
    if (deg < 0) deg += 360.0;
    h = static_cast<int>(std::floor(deg / 2.0 + 0.5));
    if (h >= 180) h -= 180;
  }
  return {h, s, v};
}

bool in_range(Hsv hsv, const mrt_hsv_range &r) {
  bool h_ok = r.h_low <= r.h_high ? (hsv.h >= r.h_low && hsv.h <= r.h_high)
                                  : (hsv.h >= r.h_low || hsv.h <= r.h_high);
  return h_ok && hsv.s >= r.s_low && hsv.s <= r.s_high && hsv.v >= r.v_low && hsv.v <= r.v_high;
}

Rgb balance(Rgb c, const RegionGains &g, int x, int y) {
  const int col = std::min(x / g.region_width, g.cols - 1), row = std::min(y / g.region_height, g.rows - 1);
  const std::array<int, 3> &k = g.gains[static_cast<size_t>(row) * g.cols + col];
  auto times = [](int v, int gain) { return std::min(255, static_cast<int>(std::floor(v * gain / 256.0 + 0.5))); };
  return {times(c.r, k[0]), times(c.g, k[1]), times(c.b, k[2])};
}

std::vector<uint8_t> segment(const std::vector<uint8_t> &mosaic, int stride, int width, int height,
                             mrt_bayer bayer, int step, const mrt_hsv_range ranges[2],
                             int num_colors, const RegionGains *gains) {
  std::vector<Rgb> rgb = debayer(mosaic, stride, width, height, bayer);
  int ow = width / step, oh = height / step;
  std::vector<uint8_t> mask(static_cast<size_t>(ow) * oh);
  for (int oy = 0; oy < oh; ++oy) {
    for (int ox = 0; ox < ow; ++ox) {
      Rgb c = rgb[static_cast<size_t>(oy * step) * width + ox * step];
      if (gains) c = balance(c, *gains, ox * step, oy * step);
      Hsv hsv = rgb_to_hsv(c);
      uint8_t bits = 0;
      for (int c = 0; c < num_colors; ++c)
        if (in_range(hsv, ranges[c])) bits |= static_cast<uint8_t>(1 << c);
      mask[static_cast<size_t>(oy) * ow + ox] = bits;
    }
  }
  return mask;
}

std::vector<uint8_t> sobel(const std::vector<uint8_t> &mask, int width, int height, int threshold,
                           bool exact) {
  static const int kx[3][3] = {{-1, 0, 1}, {-2, 0, 2}, {-1, 0, 1}};
  static const int ky[3][3] = {{-1, -2, -1}, {0, 0, 0}, {1, 2, 1}};
  std::vector<uint8_t> edges(mask.size());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t bits = 0;
      for (int c = 0; c < 2; ++c) {
        int gx = 0, gy = 0;
        for (int j = -1; j <= 1; ++j) {
          for (int i = -1; i <= 1; ++i) {
            int sx = std::clamp(x + i, 0, width - 1), sy = std::clamp(y + j, 0, height - 1);
            int p = (mask[static_cast<size_t>(sy) * width + sx] >> c) & 1 ? 255 : 0;
            gx += kx[j + 1][i + 1] * p;
            gy += ky[j + 1][i + 1] * p;
          }
        }
        double g =
            exact ? std::sqrt(double(gx) * gx + double(gy) * gy) : std::abs(gx) + std::abs(gy);
        if (g / 8.0 >= threshold) bits |= static_cast<uint8_t>(1 << c);
      }
      edges[static_cast<size_t>(y) * width + x] = bits;
    }
  }
  return edges;
}

std::vector<uint8_t> csw(const std::vector<uint8_t> &edges, int width, int height,
                         const std::vector<Offset> &offsets, int num_colors) {
  size_t plane = static_cast<size_t>(width) * height;
  std::vector<uint8_t> scores(plane * num_colors);
  for (int c = 0; c < num_colors; ++c) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        int count = 0;
        for (const Offset &o : offsets) {
          int sx = x + o.dx, sy = y + o.dy;
          if (sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
          count += (edges[static_cast<size_t>(sy) * width + sx] >> c) & 1;
        }
        scores[c * plane + static_cast<size_t>(y) * width + x] =
            static_cast<uint8_t>(std::min(count, 255));
      }
    }
  }
  return scores;
}

std::vector<uint8_t> cht(const std::vector<uint8_t> &edges, int width, int height,
                         const std::vector<Offset> &offsets, int num_colors) {
  size_t plane = static_cast<size_t>(width) * height;
  std::vector<int> acc(plane * num_colors, 0);
  for (int c = 0; c < num_colors; ++c) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        if (!((edges[static_cast<size_t>(y) * width + x] >> c) & 1)) continue;
        for (const Offset &o : offsets) {
          int ax = x - o.dx, ay = y - o.dy;
          if (ax < 0 || ay < 0 || ax >= width || ay >= height) continue;
          ++acc[c * plane + static_cast<size_t>(ay) * width + ax];
        }
      }
    }
  }
  std::vector<uint8_t> scores(acc.size());
  for (size_t i = 0; i < acc.size(); ++i) scores[i] = static_cast<uint8_t>(std::min(acc[i], 255));
  return scores;
}

std::vector<Candidate> compact(const std::vector<uint8_t> &scores, int width, int height,
                               int num_colors, int threshold) {
  std::vector<Candidate> out;
  size_t plane = static_cast<size_t>(width) * height;
  for (int c = 0; c < num_colors; ++c)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        int s = scores[c * plane + static_cast<size_t>(y) * width + x];
        if (s >= threshold) out.push_back({x, y, s, c});
      }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<uint8_t> block_map(const std::vector<uint8_t> &image, int width, int height, int block_w,
                               int block_h) {
  const int cols = (width + block_w - 1) / block_w, rows = (height + block_h - 1) / block_h;
  std::vector<uint8_t> map(static_cast<size_t>(cols) * rows, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (image[static_cast<size_t>(y) * width + x]) map[static_cast<size_t>(y / block_h) * cols + x / block_w] = 1;
  return map;
}

}  // namespace mrt::reference
