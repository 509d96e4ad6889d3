// Runs the emulated streaming form of the pipeline (kernels/stream_pipeline.cl
// built with -DMRT_STREAM_EMULATE=1) on one frame through the library's
// StreamDetectionPipeline, the tracker's own launch sequence, and reads back
// every stream's buffers so that tests can compare each band with the
// NDRange images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cl/runtime.hpp"
#include "cl/stream_defines.hpp"
#include "detect/detection_config.hpp"
#include "detect/stream_detection_pipeline.hpp"

namespace mrt::test {

struct StreamBandOutput {
  cl::StreamBand rows;
  std::vector<uint8_t> mask;     // grid rows [m0, m1)
  std::vector<uint8_t> edges;    // grid rows [e0, e1)
  std::vector<uint8_t> scores;   // grid rows [g0, g1), two bytes (colour 0, 1) per pixel
  std::vector<detect::RawCandidate> candidates;  // this band's list
  uint32_t found = 0;            // may exceed the list's capacity
};

struct StreamRun {
  std::vector<StreamBandOutput> bands;
  // What the tracker gets: the bands' lists merged, and their total count.
  std::vector<detect::RawCandidate> merged;
  uint32_t total = 0;
};

// rt must have been built with cl::emulated_stream_options(cfg, streams).
StreamRun run_stream(const cl::Runtime &rt, const detect::DetectionConfig &cfg, const std::vector<uint8_t> &mosaic);

}  // namespace mrt::test
