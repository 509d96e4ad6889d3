// What the device part of the pipeline needs to know, derived once from
// mrt_params when a tracker is created.
#pragma once

#include <cstdint>

#include "mrt/mrt.h"

namespace mrt::detect {

struct DetectionConfig {
  int width = 0, height = 0;  // full-resolution arena frame
  mrt_bayer bayer = MRT_BAYER_GRBG;
  int step = 2;               // 2: fused 2x downscale, 1: full resolution
  int num_colors = 1;
  mrt_hsv_range colors[2] = {};
  mrt_detector detector = MRT_DETECTOR_CSW;
  int votes = 16;
  int vote_threshold = 10;
  int sobel_threshold = 32;
  bool sobel_exact = false;
  float radius_px = 13.0f;     // marker ring radius at full resolution (mrt_params)
  float circle_radius = 6.0f;  // detection circle radius in detection-grid px
  uint32_t max_candidates = 262144;

  int grid_width() const { return width / step; }
  int grid_height() const { return height / step; }
};

// Packs an HSV box as the segment kernel reads it: h | s << 8 | v << 16.
inline uint32_t pack_hsv_low(const mrt_hsv_range &r) {
  return uint32_t(r.h_low) | uint32_t(r.s_low) << 8 | uint32_t(r.v_low) << 16;
}
inline uint32_t pack_hsv_high(const mrt_hsv_range &r) {
  return uint32_t(r.h_high) | uint32_t(r.s_high) << 8 | uint32_t(r.v_high) << 16;
}

}  // namespace mrt::detect
