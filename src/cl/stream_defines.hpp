// The compile-time sizes of the streaming (FPGA) form of the pipeline
// (kernels/stream_pipeline.cl) for one tracker configuration, and the rows
// each of its parallel streams handles. aoc needs line-buffer lengths and
// the circle's sample points as constants; the same -D values build the
// emulated form for PoCL (with -DMRT_STREAM_EMULATE=1). A program's build
// options (a binary's .mrtmeta record) name them, which is how a tracker on
// a streaming binary checks that its parameters fit the binary.
#pragma once

#include <string>

#include "detect/detection_config.hpp"

namespace mrt::cl {

// "-DMRT_STREAM_WIDTH=... -DMRT_STREAM_STEP=... -DMRT_STREAM_BANDS=...
//  -DMRT_STREAM_RADIUS=... -DMRT_STREAM_VOTES=... -DMRT_STREAM_OFFSETS=...
//  -DMRT_STREAM_RADIUS_PX=..." for `streams` parallel streams (1, 2 or 4).
// MRT_STREAM_RADIUS_PX (the marker radius the circle was made for) is only
// a note for the host; the kernels do not read it. Throws
// std::invalid_argument.
std::string stream_defines(const detect::DetectionConfig &cfg, int streams);

// "-DMRT_STREAM_EMULATE=1 " + stream_defines: the emulated form for PoCL.
std::string emulated_stream_options(const detect::DetectionConfig &cfg, int streams);

// The rows of one stream (band) b of `streams`, half-open, as the kernels
// compute them: it outputs score rows [g0, g1) of the detection grid, which
// needs edge rows [e0, e1) (the circle's reach), which need mask rows
// [m0, m1) (Sobel's), which need mosaic rows [y0, y1) (the debayer's).
struct StreamBand {
  int g0, g1, e0, e1, m0, m1, y0, y1;
};
StreamBand stream_band(const detect::DetectionConfig &cfg, int radius, int streams, int b);

// The streaming form's sizes as a program's build options give them.
struct StreamSizes {
  int width = 0, step = 0, bands = 0, radius = 0, votes = 0;
  std::string offsets;    // "dx0,dy0,dx1,dy1,..."
  std::string radius_px;  // MRT_STREAM_RADIUS_PX, empty where the options do not name it
  bool emulated = false;  // -DMRT_STREAM_EMULATE=1
};

// Reads the -DMRT_STREAM_* values of `options` ("-DNAME=VALUE" or
// "-D NAME=VALUE"). Throws std::invalid_argument naming the first size that
// is missing or malformed.
StreamSizes parse_stream_sizes(const std::string &options);

// Why a streaming program of `sizes` cannot track with cfg, naming the
// binary's value and cfg's; empty when it can. Compile-time sizes only:
// width, downscale, votes and the circle (radius) must match; the frame
// height must leave each stream two rows. Height, Bayer pattern, colours and
// thresholds are run-time arguments of the kernels.
std::string stream_mismatch(const StreamSizes &sizes, const detect::DetectionConfig &cfg);

}  // namespace mrt::cl
