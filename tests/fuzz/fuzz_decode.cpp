// libFuzzer target: the per-robot pose decoder on arbitrary mosaic crops,
// the part of tracking that reads pixels on the host (no OpenCL needed).
// Input: 10 header bytes (pattern, radius, crop size, cluster position,
// colours), then the mosaic bytes, repeated to fill the crop. The cluster may
// sit near or beyond the crop's edge, as candidates at a frame border do.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "decode/pose_decoder.hpp"

using namespace mrt::decode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 10) return 0;
  DecoderConfig cfg;
  cfg.bayer = static_cast<mrt_bayer>(data[0] & 3);
  cfg.radius_px = 4.0f + static_cast<float>(data[1] % 60);  // the API's 4..200, kept small
  const int w = 2 * (2 + data[2] % 80), h = 2 * (2 + data[3] % 80);
  cfg.num_colors = 1 + (data[9] & 1);
  Cluster c{};
  c.x = (static_cast<float>(data[4] | data[5] << 8) / 65535.0f * 1.5f - 0.25f) * static_cast<float>(w);
  c.y = (static_cast<float>(data[6] | data[7] << 8) / 65535.0f * 1.5f - 0.25f) * static_cast<float>(h);
  c.color = (data[9] >> 1) & (cfg.num_colors - 1);
  c.support = 1 + data[8] % 16;
  c.score_sum = c.support * 10;
  std::vector<uint8_t> mosaic(static_cast<size_t>(w) * h);
  const uint8_t* px = data + 10;
  const size_t n = size - 10;
  for (size_t i = 0; i < mosaic.size(); ++i) mosaic[i] = n ? px[i % n] : 0;
  const MosaicSource src(mosaic.data(), w, h, static_cast<size_t>(w));
  DecodedPose out;
  DecodeDiagnostics diag;
  if (decode_pose(src, cfg, c, out, &diag)) {
    // What the tracker would report as a robot must be a valid pose. By
    // contract (DecodedPose, mrt_pose) a found ring whose cells or pentagon
    // cannot be read is still reported: id -1 (MRT_ID_UNKNOWN), heading NaN.
    const float pi = 3.14159274f;
    if (!std::isfinite(out.x) || !std::isfinite(out.y) ||
        !(std::isnan(out.heading) || (out.heading >= -pi && out.heading <= pi)) || out.id < -1 || out.id > 127 ||
        !(out.confidence >= 0.0f && out.confidence <= 1.0f))
      std::abort();
  } else if (!diag.reject || !*diag.reject) {
    std::abort();  // a refusal always names its reason
  }
  return 0;
}
