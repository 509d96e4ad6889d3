// Calibration images as mrt-calibrate reads them: raw Bayer PGM (demosaiced
// with the given pattern, as the camera delivers it) or PNG (any colour
// depth), to 8-bit grey for chessboard corners.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "mrt/mrt.h"

namespace mrt::calibrate {

// False with `error` ("FILE: why") for a missing, unreadable or malformed file
// or one that is neither .pgm nor .png.
bool load_grey(const std::string& path, mrt_bayer bayer, cv::Mat& grey, std::string& error);

}  // namespace mrt::calibrate
