#include "detect/frame_detector.hpp"

#include "detect/detection_pipeline.hpp"
#include "detect/stream_detection_pipeline.hpp"

namespace mrt::detect {

std::unique_ptr<FrameDetector> make_frame_detector(const cl::Runtime &rt, const DetectionConfig &cfg) {
  if (StreamDetectionPipeline::holds_stream_kernels(rt.program()))
    return std::make_unique<StreamDetectionPipeline>(rt, cfg);
  return std::make_unique<DetectionPipeline>(rt, cfg);
}

}  // namespace mrt::detect
