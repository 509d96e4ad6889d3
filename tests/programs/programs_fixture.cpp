#include "programs_fixture.hpp"

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace mrt_test {

std::string fresh_dir(const std::string &name) {
  const char *root = std::getenv("MRT_PROGRAMS_WORKDIR");
  if (!root) throw std::runtime_error("MRT_PROGRAMS_WORKDIR is not set (run through meson test)");
  const std::string dir = std::string(root) + "/" + name;
  if (std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()) != 0)
    throw std::runtime_error("cannot make " + dir);
  return dir;
}

std::string read_text(const std::string &path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_text(const std::string &path, const std::string &text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::vector<unsigned char> read_bytes(const std::string &path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string &path, const std::vector<unsigned char> &bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
  if (!f) throw std::runtime_error("cannot write " + path);
}

bool exists(const std::string &path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

int run_mrt_clc(const std::string &args) {
  const char *clc = std::getenv("MRT_CLC");
  if (!clc) throw std::runtime_error("MRT_CLC is not set (run through meson test)");
  const int rc = std::system((std::string("'") + clc + "' " + args).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string with_record_value(const std::string &text, const std::string &key, const std::string &value) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size() + 1, key + " ") == 0) line = key + " " + value;
    out += line + "\n";
  }
  return out;
}

}  // namespace mrt_test
