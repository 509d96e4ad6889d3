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
  static std::unique_ptr<FrameStream> open(const std::vector<std::string>& inputs, bool tiles,
                                           std::string& error);

  // Fills frame (index, source, parts). kError for an unreadable frame, a
  // size that differs from the first frame's, or cameras out of step.
  ReadStatus next(Frame& frame, std::string& error);
  std::optional<size_t> frame_count() const;

 private:
  explicit FrameStream(std::vector<std::unique_ptr<FrameSource>> sources)
      : sources_(std::move(sources)) {}
  ReadStatus next_tiles(Frame& frame, std::string& error);
  bool check_size(const Frame& frame, const std::string& part_name, const Mosaic& m,
                  std::string& error);

  std::vector<std::unique_ptr<FrameSource>> sources_;  // one, or four cameras
  size_t index_ = 0;
  int first_width_ = 0, first_height_ = 0;
};

}  // namespace mrt::replay
