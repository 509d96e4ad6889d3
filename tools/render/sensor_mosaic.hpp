// The sensor end of a rendered camera image: optics blur, the Bayer mosaic,
// read noise and the 8-bit clip, for the renderer's per-camera images (rig
// scenes, chessboards) that are drawn in sRGB levels first.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "scene_spec.hpp"

namespace mrt::render {

struct SensorSpec {
  mrt_bayer bayer = MRT_BAYER_GRBG;
  double blur_sigma = 0.7;   // px, Gaussian, before mosaicking
  double noise_sigma = 2.0;  // 8-bit levels
  uint64_t noise_seed = 1;
};

// `rgb`: R, G, B levels 0..255 (blurred in place).
RenderedFrame sensor_mosaic(cv::Mat_<cv::Vec3f>& rgb, const SensorSpec& sensor);

}  // namespace mrt::render
