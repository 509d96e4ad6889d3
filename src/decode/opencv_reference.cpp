#include "decode/opencv_reference.hpp"

#include <opencv2/imgproc.hpp>

namespace mrt {
namespace decode {

int opencv_bayer_to_bgr(mrt_bayer pattern) {
  switch (pattern) {
    case MRT_BAYER_RGGB: return cv::COLOR_BayerBG2BGR;
    case MRT_BAYER_BGGR: return cv::COLOR_BayerRG2BGR;
    case MRT_BAYER_GBRG: return cv::COLOR_BayerGR2BGR;
    case MRT_BAYER_GRBG:
    default: return cv::COLOR_BayerGB2BGR;
  }
}

void opencv_ringness_image(const cv::Mat& bgr, int color, cv::Mat& out) {
  // Saturating 8-bit arithmetic: negative ringness (the other colours) is
  // as good as 0 for finding the ring, and OpenCV vectorises all of it.
  static thread_local cv::Mat planes[3], others, diff;
  cv::split(bgr, planes);
  const int ring = color == 1 ? 0 : 2;  // B or R plane
  cv::max(planes[1], planes[color == 1 ? 2 : 0], others);
  cv::subtract(planes[ring], others, diff);
  diff.convertTo(out, CV_32F);
}

}  // namespace decode
}  // namespace mrt
