// The compile-time sizes of the streaming (FPGA) form of the pipeline
// (kernels/stream_pipeline.cl) for one tracker configuration, and the rows
// each of its parallel streams handles. aoc needs line-buffer lengths and
// the circle's sample points as constants; the same -D values build the
// emulated form for PoCL (with -DMRT_STREAM_EMULATE=1).
#pragma once

#include <string>

#include "detect/detection_config.hpp"

namespace mrt::cl {

// "-DMRT_STREAM_WIDTH=... -DMRT_STREAM_STEP=... -DMRT_STREAM_BANDS=...
//  -DMRT_STREAM_RADIUS=... -DMRT_STREAM_VOTES=... -DMRT_STREAM_OFFSETS=..."
// for `streams` parallel streams (1, 2 or 4). Throws std::invalid_argument.
std::string stream_defines(const detect::DetectionConfig &cfg, int streams);

// The rows of one stream (band) b of `streams`, half-open, as the kernels
// compute them: it outputs score rows [g0, g1) of the detection grid, which
// needs edge rows [e0, e1) (the circle's reach), which need mask rows
// [m0, m1) (Sobel's), which need mosaic rows [y0, y1) (the debayer's).
struct StreamBand {
  int g0, g1, e0, e1, m0, m1, y0, y1;
};
StreamBand stream_band(const detect::DetectionConfig &cfg, int radius, int streams, int b);

}  // namespace mrt::cl
