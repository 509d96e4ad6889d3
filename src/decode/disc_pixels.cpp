#include "decode/disc_pixels.hpp"

#include <algorithm>
#include <cmath>

namespace mrt {
namespace decode {

namespace {

void pad(DiscPixels& px) {
  while (px.value.size() % kPad) {
    px.dx.push_back(0);
    px.dy.push_back(0);
    px.value.push_back(0);
    px.weight.push_back(0);
  }
}

}  // namespace

void subsample(const DiscPixels& in, int step, DiscPixels& out) {
  out.dx.clear();
  out.dy.clear();
  out.value.clear();
  out.weight.clear();
  for (size_t i = 0; i < in.count; i += std::max(step, 1)) {
    out.dx.push_back(in.dx[i]);
    out.dy.push_back(in.dy[i]);
    out.value.push_back(in.value[i]);
    out.weight.push_back(1.0f);
  }
  out.count = out.value.size();
  pad(out);
  out.black = in.black;
  out.white = in.white;
}

void collect_disc_pixels(const cv::Mat& raw, const cv::Rect& valid, double cx, double cy,
                         double max_r, DiscPixels& out) {
  out.dx.clear();
  out.dy.clear();
  out.value.clear();
  out.weight.clear();
  out.count = 0;
  out.black = out.white = 0;
  const cv::Rect box = valid & cv::Rect(0, 0, raw.cols, raw.rows);
  if (box.empty() || !std::isfinite(cx) || !std::isfinite(cy) || !(max_r > 0)) return;
  const int y0 = std::max(box.y, static_cast<int>(std::floor(cy - max_r)));
  const int y1 = std::min(box.y + box.height - 1, static_cast<int>(std::ceil(cy + max_r)));
  const int x0 = std::max(box.x, static_cast<int>(std::floor(cx - max_r)));
  const int x1 = std::min(box.x + box.width - 1, static_cast<int>(std::ceil(cx + max_r)));
  const double r2 = max_r * max_r;
  const size_t cap = static_cast<size_t>(y1 - y0 + 1) * static_cast<size_t>(std::max(0, x1 - x0 + 1)) + kPad;
  out.dx.resize(cap);
  out.dy.resize(cap);
  out.value.resize(cap);
  // Raw values are 8-bit: a histogram gives the percentiles exactly.
  int hist[256] = {0};
  size_t n = 0;
  float* dxs = out.dx.data();
  float* dys = out.dy.data();
  float* vs = out.value.data();
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = raw.ptr<uint8_t>(y);
    const double ddy = y - cy, ddy2 = ddy * ddy;
    if (ddy2 >= r2) continue;
    // The row's pixels inside the circle are one run: its ends from the
    // square root, nudged until the exact test below agrees.
    const double half = std::sqrt(r2 - ddy2);
    int xa = std::max(x0, static_cast<int>(std::floor(cx - half)) - 1);
    int xb = std::min(x1, static_cast<int>(std::ceil(cx + half)) + 1);
    auto inside = [&](int x) { return (x - cx) * (x - cx) + ddy2 < r2; };
    while (xa <= xb && !inside(xa)) ++xa;
    while (xb >= xa && !inside(xb)) --xb;
    for (int x = xa; x <= xb; ++x) {
      const double ddx = x - cx;
      dxs[n] = static_cast<float>(ddx);
      dys[n] = static_cast<float>(ddy);
      vs[n] = row[x];
      ++hist[row[x]];
      ++n;
    }
  }
  out.dx.resize(n);
  out.dy.resize(n);
  out.value.resize(n);
  out.count = n;
  out.weight.assign(out.count, 1.0f);
  pad(out);
  if (out.count < 8) return;
  // The k-th smallest value, k = 10 % and 85 % of the pixels.
  auto kth = [&hist](size_t k) {
    size_t cum = 0;
    for (int b = 0; b < 256; ++b) {
      cum += static_cast<size_t>(hist[b]);
      if (cum > k) return static_cast<float>(b);
    }
    return 255.0f;
  };
  out.black = kth(n / 10);
  out.white = kth(n * 85 / 100);
}

}  // namespace decode
}  // namespace mrt
