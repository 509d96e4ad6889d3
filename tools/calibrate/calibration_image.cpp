#include "calibration_image.hpp"

#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/pgm_io.hpp"

namespace mrt::calibrate {
namespace {

// OpenCV names a Bayer pattern by the 2 x 2 block starting at pixel (1, 1):
// MARKER.md's GRBG (row 0 "G R") is OpenCV's GB.
int demosaic_code(mrt_bayer bayer) {
  switch (bayer) {
    case MRT_BAYER_RGGB: return cv::COLOR_BayerBG2GRAY;
    case MRT_BAYER_BGGR: return cv::COLOR_BayerRG2GRAY;
    case MRT_BAYER_GBRG: return cv::COLOR_BayerGR2GRAY;
    case MRT_BAYER_GRBG:
    default: return cv::COLOR_BayerGB2GRAY;
  }
}

}  // namespace

bool load_grey(const std::string& path, mrt_bayer bayer, cv::Mat& grey, std::string& error) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pgm") {
    mrt::tools::GrayImage raw;
    if (!mrt::tools::read_pgm(path, raw, error)) return false;
    const cv::Mat mosaic(raw.height, raw.width, CV_8U, raw.pixels.data());
    cv::cvtColor(mosaic, grey, demosaic_code(bayer));
    return true;
  }
  if (ext == ".png") {
    if (!std::filesystem::is_regular_file(path)) {
      error = path + ": no such file";
      return false;
    }
    cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (img.empty()) {
      error = path + ": not a readable PNG";
      return false;
    }
    grey = img;
    return true;
  }
  error = path + ": not a .pgm (raw Bayer) or .png image";
  return false;
}

}  // namespace mrt::calibrate
