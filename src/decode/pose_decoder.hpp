// Per-cluster robot decoding: sub-pixel ring centre, heading from the
// pentagon, ID from the barcode, and rejection of everything that is not a
// marker (red distractors, clutter).
#ifndef MRT_DECODE_POSE_DECODER_HPP
#define MRT_DECODE_POSE_DECODER_HPP

#include "decode/clustering.hpp"
#include "decode/mosaic_source.hpp"
#include "mrt/mrt.h"

namespace mrt {
namespace decode {

struct DecoderConfig {
  float radius_px = 13.0f;  // outer ring radius R at full resolution
  mrt_bayer bayer = MRT_BAYER_GRBG;
  int num_colors = 1;       // 1: red rings only; 2: red and blue
};

struct DecodedPose {
  float x = 0, y = 0;  // ring centre, frame px
  float heading = 0;   // radians, (-pi, pi]
  int id = -1;         // 0..63 red, 64..127 blue
  mrt_color color = MRT_COLOR_RED;
  float confidence = 0;  // 0..1
};

// What the decoder measured, for tests and tuning; filled as far as it got.
struct DecodeDiagnostics {
  double ring_level = 0, ring_residual = 0, r_inner = 0, r_outer = 0, interior = 0;
  int rays_visible = 0, rays_good = 0;
  double pentagon_score = 0, marker_score = 0, correlation = 0, id_margin = 0, black = 0, white = 0;
  const char* reject = "";  // why it returned false ("" when it did not)
};

bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out);
bool decode_pose(const MosaicSource& src, const DecoderConfig& cfg, const Cluster& cluster,
                 DecodedPose& out, DecodeDiagnostics* diag);

}  // namespace decode
}  // namespace mrt

#endif
