// Chessboard images through a calibrated camera (issue 12), for
// mrt-calibrate's intrinsics: a flat board of cols x rows inner corners
// (OpenCV's pattern size) of square_mm squares with a one-square white
// border, at seeded poses (tilted 10..40 deg, 40..70 % of the image across,
// spread over a 3 x 3 grid of image regions), each pixel traced back through
// the lens and met with the board plane, 4 x 4 samples per pixel near square
// edges.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "common/rig_file.hpp"
#include "pixel_rays.hpp"
#include "scene_spec.hpp"
#include "sensor_mosaic.hpp"

namespace mrt::render {

struct ChessboardSpec {
  int cols = 9, rows = 6;  // inner corners; corner (i, j) is at (i, j, 0) x square_mm on the board
  double square_mm = 40;
};

// Board -> camera (x_cam = R(rvec) X_board + tvec), OpenCV's convention as
// calibrateCamera returns it.
struct BoardPose {
  cv::Vec3d rvec, tvec;
};

// `count` poses with the whole board (border included) inside the image.
// Throws std::invalid_argument for a bad spec or a board that fits nowhere.
std::vector<BoardPose> chessboard_poses(const mrt::tools::CameraCalibration& cam, const ChessboardSpec& board,
                                        int count, uint64_t seed);

RenderedFrame render_chessboard(const mrt::tools::CameraCalibration& cam, const PixelRays& rays,
                                const ChessboardSpec& board, const BoardPose& pose, const SensorSpec& sensor);

}  // namespace mrt::render
