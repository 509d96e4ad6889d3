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
  const size_t expect = static_cast<size_t>(4 * r2) + kPad;
  out.dx.reserve(expect);
  out.dy.reserve(expect);
  out.value.reserve(expect);
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = raw.ptr<uint8_t>(y);
    for (int x = x0; x <= x1; ++x) {
      const double ddx = x - cx, ddy = y - cy;
      if (ddx * ddx + ddy * ddy >= r2) continue;
      out.dx.push_back(static_cast<float>(ddx));
      out.dy.push_back(static_cast<float>(ddy));
      out.value.push_back(row[x]);
    }
  }
  out.count = out.value.size();
  out.weight.assign(out.count, 1.0f);
  pad(out);
  if (out.count < 8) return;
  std::vector<float> v(out.value.begin(), out.value.begin() + out.count);
  const size_t lo = v.size() / 10, hi = v.size() * 85 / 100;
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  out.black = v[lo];
  std::nth_element(v.begin(), v.begin() + hi, v.end());
  out.white = v[hi];
}

}  // namespace decode
}  // namespace mrt
