// Helpers shared by the render tests: scratch folders and the test data path.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace mrt_test {

// A fresh folder under the system temp dir, removed when the test ends.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("mrt-render-test-" + tag + "-" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// MRT_TESTDATA (set by meson), else the shared folder next to the checkout.
inline std::filesystem::path testdata_dir() {
  const char* env = std::getenv("MRT_TESTDATA");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path("/work/shared/testdata");
}

}  // namespace mrt_test
