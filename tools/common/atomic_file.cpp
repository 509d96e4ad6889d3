#include "atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace mrt::tools {

bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&)>& fill,
                           std::string& error) {
  const std::string tmp = path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = tmp + ": cannot open for writing";
      return false;
    }
    const bool filled = fill(out);
    out.flush();
    if (!filled || !out) {
      out.close();
      std::remove(tmp.c_str());
      error = tmp + ": write failed (disk full?)";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    error = path + ": cannot rename temporary file: " + ec.message();
    return false;
  }
  return true;
}

}  // namespace mrt::tools
