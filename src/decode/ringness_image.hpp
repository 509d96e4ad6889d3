// The "ringness" channel the ring is found in: the ring colour minus the
// larger other channel, clipped at 0. The ring is a bright annulus there;
// white, black and grey (disc, pentagon, floor) are ~0.
#ifndef MRT_DECODE_RINGNESS_IMAGE_HPP
#define MRT_DECODE_RINGNESS_IMAGE_HPP

#include <opencv2/core.hpp>

#include "mrt/mrt.h"

namespace mrt {
namespace decode {

// R - max(G, B) (colour 0, red) or B - max(R, G) (colour 1, blue) of a BGR
// crop, clipped at 0, as CV_32F.
void ringness_image(const cv::Mat& bgr, int color, cv::Mat& out);

// The same straight from a raw mosaic crop (CV_8UC1, `pattern` at its
// top-left pixel): equal to ringness_image of OpenCV's bilinear demosaic
// (cvtColor Bayer..2BGR) on every pixel but the crop's outer one, which is
// set to 0 (demosaiced values there are extrapolated; nothing reads them).
// No BGR image, no per-channel planes.
// With `roi`, the pixels inside it are computed, and those of its rows up
// to a few more columns (the loop's full steps); the others are left as
// they were: keep readers inside roi.
void ringness_from_mosaic(const cv::Mat& raw, mrt_bayer pattern, int color, cv::Mat& out,
                          const cv::Rect* roi = nullptr);

}  // namespace decode
}  // namespace mrt

#endif
