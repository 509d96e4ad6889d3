// What a synthetic frame contains: markers, distractors, imaging conditions,
// and the imperfections of a real rig's optics (all off by default).
// Places (robots, motion, distractors, cables, glints) are in undistorted
// scene pixels: the frame's pixels before each camera's lens (tile_lens.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::render {

struct RobotSpec {
  int id = 0;  // 0..63; the colour is separate, as in the truth files
  double x = 0, y = 0, heading = 0;  // at mid-exposure
  mrt_color color = MRT_COLOR_RED;
  // Displacement over the exposure, centred on (x, y): the marker is drawn
  // time-averaged from (x, y) - motion / 2 to (x, y) + motion / 2.
  double motion_x = 0, motion_y = 0;
  // The barcode drawn, where it is not `id`'s (a misprint, 0..63); -1 draws
  // `id`. The truth keeps `id`.
  int printed_id = -1;
};

// Flat-coloured shapes that look like ring colour but are not markers.
// Disc: radius a. Rect: half-length a along `angle`, half-width b.
// Line: a segment of half-length a along `angle` with round caps, half-thickness b.
struct Distractor {
  enum Kind { Disc, Rect, Line } kind = Disc;
  double x = 0, y = 0, a = 0, b = 0, angle = 0;
  uint8_t r = 220, g = 40, b_ = 40;
};

// A dark cable lying over everything: a strip `width` px wide with round
// ends and soft edges, through (x, y) along `angle`, half_length px each way.
struct Cable {
  double x = 0, y = 0, angle = 0, half_length = 0, width = 2;
};

// A specular glint: a Gaussian spot of `sigma` px in the image, adding
// `level` to all three channels after the optics blur (it saturates), at
// the image of scene point (x, y).
struct Glint {
  double x = 0, y = 0, sigma = 1.5, level = 200;
};

struct SceneSpec {
  int width = 2048, height = 2048;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  double radius_px = 13.0;
  std::vector<RobotSpec> robots;
  std::vector<Distractor> distractors;
  double noise_sigma = 3.0;      // Gaussian sensor noise, 8-bit levels
  double blur_sigma = 0.7;       // optics blur (defocus), px (on the RGB image, before mosaicking)
  double floor_level = 90, floor_texture = 12;  // grey floor mean and texture amplitude
  double light_gradient = 0.15;  // smooth multiplicative lighting variation (+-)
  double camera_gain[4] = {1, 1, 1, 1};  // per 2x2 quadrant: 0 TL, 1 TR, 2 BL, 3 BR

  // Optics of a real rig; per-camera arrays are in camera_gain's order. A
  // robot's camera is the one whose tile holds its undistorted centre.
  double distortion[4] = {0, 0, 0, 0};    // barrel d of each camera's lens, 0..0.15 (tile_lens.hpp)
  double radius_scale[4] = {1, 1, 1, 1};  // markers in camera k drawn with radius radius_px * s_k
  // Tilt: markers in camera k are squashed about their centre by
  // cos(tilt_deg) along the image direction tilt_direction[k] (rad), the
  // local picture of a camera leaning that way.
  double tilt_deg = 0;
  double tilt_direction[4] = {0, 0, 0, 0};
  std::vector<Cable> cables;  // drawn over markers and distractors
  std::vector<Glint> glints;
  // Gains on every level after blur and lighting, before noise and the
  // 8-bit clip, with camera_gain: exposure per camera, white balance per
  // camera and channel (R, G, B).
  double exposure[4] = {1, 1, 1, 1};
  double white_balance[4][3] = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  uint64_t seed = 1;
  // The sensor noise's own seed, for frames of one scene that differ only in
  // their noise (a sequence keeps floor and lighting from `seed`); 0 draws the
  // noise from `seed` as well.
  uint64_t noise_seed = 0;
};

struct RenderedFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> mosaic;  // stride == width
};

}  // namespace mrt::render
