// libFuzzer target: mrt-replay's PNG frame reader (read_mosaic_image in
// tools/replay/frame_source.cpp: its own chunk and header checks, then
// OpenCV's imdecode) on any bytes. The input goes into a memfd and is read
// back through /proc/self/fd (a name without ".pgm", so the PNG branch).
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/pgm_io.hpp"
#include "frame_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const int fd = ::memfd_create("fuzz-png", 0);
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (fd < 0 || ::ftruncate(fd, 0) != 0) std::abort();
  if (size && ::pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)) std::abort();
  mrt::replay::Mosaic m;
  std::string error;
  if (mrt::replay::read_mosaic_image(path, m, error)) {
    // A frame is one 8-bit plane, stride == width, within the reader's limits.
    if (m.width <= 0 || m.height <= 0 || m.width > mrt::tools::kMaxPgmSide ||
        m.height > mrt::tools::kMaxPgmSide ||
        m.pixels.size() != static_cast<size_t>(m.width) * static_cast<size_t>(m.height))
      std::abort();
  } else if (error.empty() || error.find('\n') != std::string::npos || error.find(path) != 0) {
    std::abort();  // every failure names the file and explains itself in one line
  }
  return 0;
}
