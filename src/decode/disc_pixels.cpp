#include "decode/disc_pixels.hpp"

#include <algorithm>
#include <cmath>

namespace mrt {
namespace decode {

void collect_disc_pixels(const cv::Mat& raw, const cv::Rect& valid, double cx, double cy,
                         double max_r, DiscPixels& out) {
  out.dx.clear();
  out.dy.clear();
  out.value.clear();
  out.black = out.white = 0;
  const cv::Rect box = valid & cv::Rect(0, 0, raw.cols, raw.rows);
  if (box.empty() || !std::isfinite(cx) || !std::isfinite(cy) || !(max_r > 0)) return;
  const int y0 = std::max(box.y, static_cast<int>(std::floor(cy - max_r)));
  const int y1 = std::min(box.y + box.height - 1, static_cast<int>(std::ceil(cy + max_r)));
  const int x0 = std::max(box.x, static_cast<int>(std::floor(cx - max_r)));
  const int x1 = std::min(box.x + box.width - 1, static_cast<int>(std::ceil(cx + max_r)));
  const double r2 = max_r * max_r;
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
  if (out.value.size() < 8) return;
  std::vector<float> v = out.value;
  const size_t lo = v.size() / 10, hi = v.size() * 85 / 100;
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  out.black = v[lo];
  std::nth_element(v.begin(), v.begin() + hi, v.end());
  out.white = v[hi];
}

float sample_raw(const cv::Mat& raw, double x, double y) {
  x = std::clamp(x, 0.0, raw.cols - 1.0);
  y = std::clamp(y, 0.0, raw.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), raw.cols - 2);
  const int y0 = std::min(static_cast<int>(y), raw.rows - 2);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const uint8_t* r0 = raw.ptr<uint8_t>(y0) + x0;
  const uint8_t* r1 = raw.ptr<uint8_t>(y0 + 1) + x0;
  return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
}

}  // namespace decode
}  // namespace mrt
