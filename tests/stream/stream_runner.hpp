// Runs the emulated streaming form of the pipeline (kernels/stream_pipeline.cl
// built with -DMRT_STREAM_EMULATE=1) on one frame, the way the FPGA host
// would run its channels, but stage after stage on one queue, and keeps
// every stream so that tests can compare each band with the NDRange images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cl/runtime.hpp"
#include "cl/stream_defines.hpp"
#include "detect/detection_config.hpp"
#include "detect/detection_pipeline.hpp"

namespace mrt::test {

struct StreamBandOutput {
  cl::StreamBand rows;
  std::vector<uint8_t> mask;     // grid rows [m0, m1)
  std::vector<uint8_t> edges;    // grid rows [e0, e1)
  std::vector<uint8_t> scores;   // grid rows [g0, g1), two bytes (colour 0, 1) per pixel
  std::vector<detect::RawCandidate> candidates;
  uint32_t found = 0;            // may exceed the list's capacity
};

// -DMRT_STREAM_EMULATE=1 plus the sizes of cfg with `streams` bands.
std::string emulated_stream_options(const detect::DetectionConfig &cfg, int streams);

// rt must have been built with emulated_stream_options(cfg, streams).
std::vector<StreamBandOutput> run_stream(const cl::Runtime &rt, const detect::DetectionConfig &cfg,
                                         int streams, const std::vector<uint8_t> &mosaic);

}  // namespace mrt::test
