// Helpers of the mrt-replay tests: scratch folders, files, and running the
// built binary (its path comes from the MRT_REPLAY_BIN environment variable).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace replay_test {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("mrt-replay-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& rel) const { return (path_ / rel).string(); }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

inline std::string testdata(const std::string& rel) {
  const char* root = std::getenv("MRT_TESTDATA");
  return std::string(root ? root : "../shared/testdata") + "/" + rel;
}

// The OpenCL device of the end-to-end runs: PoCL unless told otherwise.
inline std::string test_device() {
  const char* spec = std::getenv("MRT_TEST_DEVICE");
  return spec ? spec : "pocl";
}

// A P5 header plus w*h bytes of `value`.
inline std::string pgm_bytes(int w, int h, uint8_t value = 128) {
  return "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n" +
         std::string(static_cast<size_t>(w) * h, static_cast<char>(value));
}

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline RunResult run_replay(const std::vector<std::string>& args) {
  const char* bin = std::getenv("MRT_REPLAY_BIN");
  RunResult r;
  if (!bin) {
    r.err = "MRT_REPLAY_BIN is not set";
    return r;
  }
  TempDir io;
  std::string cmd = shell_quote(bin);
  for (const std::string& a : args) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(io / "out") + " 2>" + shell_quote(io / "err") + " </dev/null";
  int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(io / "out");
  r.err = read_file(io / "err");
  return r;
}

}  // namespace replay_test
