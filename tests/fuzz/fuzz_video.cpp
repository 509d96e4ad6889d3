// libFuzzer target: mrt-replay's video input (tools/replay/frame_source.cpp's
// VideoSource through FrameStream, OpenCV's FFmpeg backend underneath) on any
// bytes, read as mrt-replay reads an INPUT: FrameStream::open, then frames
// until the end, an error or kMaxFrames. The input goes into a memfd, opened
// by FFmpeg as /proc/self/fd/N: no temp file to clean up, no disk traffic.
// FFmpeg is not instrumented (Debian's build): what is checked is our code
// around it and what it hands us: every frame a non-empty 8-bit plane with
// stride == width and the first frame's size, every refusal a one-line
// message naming the input.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "frame_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const int fd = ::memfd_create("fuzz-video", 0);
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (fd < 0 || ::ftruncate(fd, 0) != 0) std::abort();
  if (size && ::pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)) std::abort();
  std::string error;
  auto stream = mrt::replay::FrameStream::open({path}, false, error);
  if (!stream) {
    if (error.empty() || error.find('\n') != std::string::npos || error.find(path) != 0) std::abort();
    return 0;
  }
  constexpr int kMaxFrames = 8;  // a fuzzed header may claim millions
  int width = 0, height = 0;
  for (int i = 0; i < kMaxFrames; ++i) {
    mrt::replay::Frame f;
    error.clear();
    const mrt::replay::ReadStatus s = stream->next(f, error);
    if (s == mrt::replay::ReadStatus::kEnd) break;
    if (s == mrt::replay::ReadStatus::kError) {
      if (error.empty() || error.find('\n') != std::string::npos) std::abort();
      break;
    }
    if (f.parts.size() != 1 || f.index != static_cast<size_t>(i)) std::abort();
    const mrt::replay::Mosaic& m = f.parts[0];
    if (m.width <= 0 || m.height <= 0 ||
        m.pixels.size() != static_cast<size_t>(m.width) * static_cast<size_t>(m.height))
      std::abort();
    if (i == 0) {
      width = m.width;
      height = m.height;
    } else if (m.width != width || m.height != height) {
      std::abort();  // FrameStream refuses a size change
    }
  }
  return 0;
}
