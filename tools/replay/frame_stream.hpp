// The command line's INPUTs as one ordered stream of frames: concatenated,
// or four cameras tiled, with every frame checked against the first one's size.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frame_source.hpp"

namespace mrt::replay {

class FrameStream {
 public:
  // Opens every input up front, so a missing one fails before any tracking.
  // per_camera (--calibration): every input is one camera (any number, each
  // of its own size), read in step like tiles.
  static std::unique_ptr<FrameStream> open(const std::vector<std::string>& inputs, bool tiles,
                                           bool per_camera, std::string& error);
  static std::unique_ptr<FrameStream> open(const std::vector<std::string>& inputs, bool tiles,
                                           std::string& error) {
    return open(inputs, tiles, false, error);
  }

  // Fills frame (index, source, parts). kError for an unreadable frame, a
  // size that differs from the first frame's, or cameras out of step.
  ReadStatus next(Frame& frame, std::string& error);
  std::optional<size_t> frame_count() const;

 private:
  FrameStream(std::vector<std::unique_ptr<FrameSource>> sources, bool per_camera)
      : sources_(std::move(sources)), per_camera_(per_camera) {}
  ReadStatus next_tiles(Frame& frame, std::string& error);
  bool check_size(const Frame& frame, size_t part, const std::string& part_name, const Mosaic& m,
                  std::string& error);

  std::vector<std::unique_ptr<FrameSource>> sources_;  // one, four tiled cameras, or per_camera_'s
  bool per_camera_ = false;
  size_t index_ = 0;
  // Per part (camera): the first frame's size, which later ones must have.
  std::vector<int> first_width_, first_height_;
};

}  // namespace mrt::replay
