// What a synthetic frame contains: markers, distractors, imaging conditions.
#pragma once

#include <cstdint>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::render {

struct RobotSpec {
  int id = 0;  // 0..63; the colour is separate, as in the truth files
  double x = 0, y = 0, heading = 0;
  mrt_color color = MRT_COLOR_RED;
};

// Flat-coloured shapes that look like ring colour but are not markers.
// Disc: radius a. Rect: half-length a along `angle`, half-width b.
// Line: a segment of half-length a along `angle` with round caps, half-thickness b.
struct Distractor {
  enum Kind { Disc, Rect, Line } kind = Disc;
  double x = 0, y = 0, a = 0, b = 0, angle = 0;
  uint8_t r = 220, g = 40, b_ = 40;
};

struct SceneSpec {
  int width = 2048, height = 2048;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  double radius_px = 13.0;
  std::vector<RobotSpec> robots;
  std::vector<Distractor> distractors;
  double noise_sigma = 3.0;      // Gaussian sensor noise, 8-bit levels
  double blur_sigma = 0.7;       // optics blur, px (on the RGB image, before mosaicking)
  double floor_level = 90, floor_texture = 12;  // grey floor mean and texture amplitude
  double light_gradient = 0.15;  // smooth multiplicative lighting variation (+-)
  double camera_gain[4] = {1, 1, 1, 1};  // per 2x2 quadrant: 0 TL, 1 TR, 2 BL, 3 BR
  uint64_t seed = 1;
};

struct RenderedFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> mosaic;  // stride == width
};

}  // namespace mrt::render
