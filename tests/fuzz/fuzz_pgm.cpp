// libFuzzer target: the PGM reader (tools/common/pgm_io.cpp) on any bytes.
// read_pgm takes a path, so the input goes into a memfd and is read back
// through /proc/self/fd: no disk traffic per run.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/pgm_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const int fd = ::memfd_create("fuzz-pgm", 0);
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (fd < 0 || ::ftruncate(fd, 0) != 0) std::abort();
  if (size && ::pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)) std::abort();
  mrt::tools::GrayImage img;
  std::string error;
  if (mrt::tools::read_pgm(path, img, error)) {
    // A success must be self-consistent and within the reader's own limits.
    if (img.width <= 0 || img.height <= 0 || img.width > mrt::tools::kMaxPgmSide ||
        img.height > mrt::tools::kMaxPgmSide ||
        img.pixels.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) ||
        img.pixels.size() > size)
      std::abort();
  } else if (error.empty() || error.find('\n') != std::string::npos) {
    std::abort();  // every failure explains itself in one line
  }
  return 0;
}
