// The OpenCV forms of what the decoder computes without OpenCV, for the
// tests and mrt-bench to compare against. Not part of libmrt (it links no
// OpenCV): built as mrt_decode_opencv in src/decode/meson.build.
#ifndef MRT_DECODE_OPENCV_REFERENCE_HPP
#define MRT_DECODE_OPENCV_REFERENCE_HPP

#include <opencv2/core.hpp>

#include "decode/image.hpp"
#include "mrt/mrt.h"

namespace mrt {
namespace decode {

// The OpenCV cvtColor code that demosaics a mosaic of `pattern` to BGR.
// OpenCV names a pattern by the second row's 2nd and 3rd pixels, so sensor
// RGGB is OpenCV's "BayerBG".
int opencv_bayer_to_bgr(mrt_bayer pattern);

// R - max(G, B) (colour 0, red) or B - max(R, G) (colour 1, blue) of a BGR
// crop, clipped at 0, as CV_32F: ringness_from_mosaic's reference.
void opencv_ringness_image(const cv::Mat& bgr, int color, cv::Mat& out);

// An Image's pixels seen as a cv::Mat (no copy; valid while the Image is).
inline cv::Mat cv_view(const Image& img) {
  return cv::Mat(img.rows, img.cols, img.type() == kQuad8 ? CV_8UC4 : CV_8UC1, img.data, img.step);
}

// A cv::Mat (CV_8UC1 or CV_8UC4) copied into an Image.
inline Image image_from(const cv::Mat& m) {
  Image out(m.rows, m.cols, m.type() == CV_8UC4 ? kQuad8 : kGray8);
  for (int y = 0; y < m.rows; ++y) std::memcpy(out.ptr<uint8_t>(y), m.ptr<uint8_t>(y), out.step);
  return out;
}

}  // namespace decode
}  // namespace mrt

#endif
