#include "sensor_mosaic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "marker_renderer.hpp"
#include "rng.hpp"

namespace mrt::render {

RenderedFrame sensor_mosaic(cv::Mat_<cv::Vec3f>& rgb, const SensorSpec& s) {
  if (!(s.blur_sigma >= 0 && s.blur_sigma <= 50)) throw std::invalid_argument("sensor: blur sigma must be 0..50");
  if (!(s.noise_sigma >= 0 && s.noise_sigma <= 255)) throw std::invalid_argument("sensor: noise sigma must be 0..255");
  if (s.blur_sigma > 0) cv::GaussianBlur(rgb, rgb, cv::Size(0, 0), s.blur_sigma, s.blur_sigma, cv::BORDER_REFLECT);
  Rng noise = Rng::stream(s.noise_seed, 0x5E2503ull);
  RenderedFrame out;
  out.width = rgb.cols;
  out.height = rgb.rows;
  out.mosaic.resize(static_cast<size_t>(rgb.cols) * rgb.rows);
  int chan[2][2];
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) chan[j][i] = bayer_channel(s.bayer, i, j);
  for (int y = 0; y < rgb.rows; ++y) {
    const cv::Vec3f* row = rgb[y];
    uint8_t* dst = &out.mosaic[static_cast<size_t>(y) * rgb.cols];
    for (int x = 0; x < rgb.cols; ++x) {
      double v = row[x][chan[y & 1][x & 1]];
      if (s.noise_sigma > 0) v += s.noise_sigma * noise.gaussian();
      dst[x] = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

}  // namespace mrt::render
