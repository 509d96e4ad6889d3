#include "detect/frame_detector.hpp"

#include "detect/detection_pipeline.hpp"
#include "detect/stream_detection_pipeline.hpp"

namespace mrt::detect {

std::unique_ptr<FrameDetector> make_frame_detector(const cl::Runtime &rt, const DetectionConfig &cfg) {
  if (StreamDetectionPipeline::holds_stream_kernels(rt.program()))
    return std::make_unique<StreamDetectionPipeline>(rt, cfg);
  return std::make_unique<DetectionPipeline>(rt, cfg);
}

void enqueue_tile_upload(cl_command_queue queue, cl_mem mosaic, int width, int height,
                         const uint8_t *const tiles[4], size_t tile_stride, cl::Event events[4]) {
  const size_t tw = size_t(width) / 2, th = size_t(height) / 2;
  const size_t region[3] = {tw, th, 1};
  const size_t host_origin[3] = {0, 0, 0};
  for (int i = 0; i < 4; ++i) {
    const size_t dev_origin[3] = {(i & 1) * tw, (i >> 1) * th, 0};
    cl::cl_check(clEnqueueWriteBufferRect(queue, mosaic, CL_FALSE, dev_origin, host_origin, region, size_t(width), 0,
                                          tile_stride, 0, tiles[i], 0, nullptr, events[i].out()),
                 "upload tile");
  }
}

}  // namespace mrt::detect
