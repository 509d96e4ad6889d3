// --overlay: the frames in colour with every tracked robot drawn on them,
// as a folder of PNGs or one video.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <vector>

#include "frame_result.hpp"
#include "frame_source.hpp"
#include "mrt/mrt.h"
#include "replay_options.hpp"
#include "rig_file.hpp"

namespace mrt::replay {

// Below this a pose is drawn dashed, in the warning colour.
constexpr float kLowConfidence = 0.5f;

// OpenCV's demosaic code for a MARKER.md pattern (OpenCV names a pattern by
// the second row's second and third pixels, not by the top-left block).
int opencv_bayer_code(mrt_bayer bayer);

// The arena mosaic (tiles put back in their quadrants) demosaiced to BGR.
cv::Mat demosaic_frame(const Frame& frame, mrt_bayer bayer);

// --calibration: each camera's view demosaiced on its own and laid in a
// grid of ceil(sqrt(n)) columns, cells as large as the largest camera;
// camera_origin(i) is where camera i's pixel (0, 0) lands.
struct CameraGrid {
  int columns = 1, cell_width = 0, cell_height = 0;
  cv::Point camera_origin(size_t i) const {
    return {int(i % size_t(columns)) * cell_width, int(i / size_t(columns)) * cell_height};
  }
};
CameraGrid camera_grid(const Frame& frame);
cv::Mat demosaic_cameras(const Frame& frame, const CameraGrid& grid, mrt_bayer bayer);

// Crops `bgr` (clipped to the frame) and scales small crops up so markers
// stay legible, then draws ring, heading arrow and ID of each pose ("?" for
// an unknown ID, no arrow for an unknown heading), and each of
// `rejections` as a cyan circle of its fitted radius (a cross where none
// was fitted) labelled with its reason. radius_px sizes lines and labels,
// and the rings of poses without a fitted radius.
cv::Mat draw_overlay(const cv::Mat& bgr, const std::vector<mrt_pose>& poses, float radius_px,
                     const std::optional<CropRect>& crop, const std::vector<mrt_rejection>& rejections = {});

class OverlayWriter {
 public:
  // A path ending in .mkv (FFV1, lossless) or .avi (MJPG) is a video; any
  // other path is a folder (created if missing) that gets NAME.png per frame.
  // radius_px 0 (estimated): marks are sized by each frame's tracked radius.
  // explain: draw the frame's rejected clusters too.
  bool open(const std::string& path, mrt_bayer bayer, float radius_px, std::optional<CropRect> crop,
            bool explain, std::string& error);
  // --calibration: the rig, so each pose is drawn in the view of the camera
  // whose pixels it is in, over the field's grid as each camera sees it.
  void set_rig(const tools::RigCalibration& rig);
  bool write(const Frame& frame, const FrameResult& result, std::string& error);
  bool finish(std::string& error);

 private:
  std::string path_;
  bool video_ = false;
  int fourcc_ = 0;
  cv::VideoWriter writer_;
  cv::Size video_size_;
  mrt_bayer bayer_ = MRT_BAYER_GRBG;
  float radius_px_ = 13.0f;  // until a frame says what it was tracked with
  std::optional<CropRect> crop_;
  bool explain_ = false;
  std::vector<int> camera_ids_;
  // Per camera: the field grid's segments in its pixels (a 500 mm grid on
  // the floor, the field axes apart), projected once.
  struct GridLines {
    std::vector<std::pair<cv::Point2f, cv::Point2f>> lines, axes;
  };
  std::vector<GridLines> grids_;
};

}  // namespace mrt::replay
