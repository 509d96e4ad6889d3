// Where frames come from: image folders, single images, lossless videos, and
// four of those tiled 2 x 2. Every source yields 8-bit mosaics in order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mrt::replay {

struct Mosaic {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major, stride == width
};

// One tracking input: a whole arena frame, or the four camera tiles
// (0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right).
struct Frame {
  size_t index = 0;
  std::string source;  // "000000.pgm", or "VIDEO.mkv/000012" for video frames
  std::vector<Mosaic> parts;
  bool per_camera = false;  // --calibration: parts are the rig's cameras, each its own view

  bool tiled() const { return !per_camera && parts.size() == 4; }
  int arena_width() const;
  int arena_height() const;
};

enum class ReadStatus { kFrame, kEnd, kError };

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // kFrame fills name and image; kError explains in error (naming the file).
  virtual ReadStatus next(std::string& name, Mosaic& image, std::string& error) = 0;
  // Frames still to come, when known (ETA); video counts are estimates.
  virtual std::optional<size_t> frame_count() const = 0;
};

// Folder -> its .pgm/.png files sorted by name; image file -> that image;
// any other file -> a video. Fails (nullptr + error) for a missing path, an
// empty folder or a video OpenCV cannot open.
std::unique_ptr<FrameSource> open_input(const std::string& path, std::string& error);

// The INPUTs of the command line one after the other.
std::unique_ptr<FrameSource> concat_sources(std::vector<std::unique_ptr<FrameSource>> parts);

// Reads one image file: binary PGM, or an 8-bit single-channel PNG.
bool read_mosaic_image(const std::string& path, Mosaic& out, std::string& error);

bool is_image_file_name(const std::string& path);

// The file name's extension in lower case (".pgm", ".mkv"; "" without one):
// how inputs and overlay videos are told apart.
std::string lower_extension(const std::string& path);

}  // namespace mrt::replay
