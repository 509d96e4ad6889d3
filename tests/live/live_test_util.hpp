// Helpers of the live tests: scratch folders, child processes with a time
// bound, pose lines, scoring against a scene's truth.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pose_score.hpp"
#include "truth_json.hpp"

namespace live_test {

// A folder to write into: made fresh and removed at the end (TempDir), or
// one the user asked to keep (KeptDir).
class Dir {
 public:
  virtual ~Dir() = default;
  std::string operator/(const std::string& rel) const { return path_ + "/" + rel; }
  const std::string& str() const { return path_; }

 protected:
  std::string path_;
};

class TempDir : public Dir {
 public:
  TempDir();
  ~TempDir() override;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

class KeptDir : public Dir {
 public:
  explicit KeptDir(const std::string& path);
};

// A child process with stdout and stderr in files; killed (SIGKILL) if it
// outlives its bound, so no test can hang.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& out_path,
        const std::string& err_path, const std::string& stdin_path = "");
  ~Child();
  // Exit status, or -1 if it had to be killed after timeout_s.
  int wait(double timeout_s);
  void send_signal(int sig);
  int pid() const { return pid_; }

 private:
  int pid_ = -1;
  bool done_ = false;
  int status_ = -1;
};

// A UDP socket on 127.0.0.1 with a port of the kernel's choosing (recv
// bounded by timeout_s): the only place the tests send packets to.
struct LoopbackReceiver {
  int fd = -1;
  uint16_t port = 0;
  explicit LoopbackReceiver(int timeout_s);
  ~LoopbackReceiver();
  LoopbackReceiver(const LoopbackReceiver&) = delete;
  LoopbackReceiver& operator=(const LoopbackReceiver&) = delete;
  std::string target() const { return "127.0.0.1:" + std::to_string(port); }
};

std::string read_text(const std::string& path);
std::vector<nlohmann::json> json_lines(const std::string& path);
std::string env_or_die(const char* name);

// The robots of one pose line as score.py sees them.
std::vector<mrt::tools::ScoredPose> scored_poses(const nlohmann::json& line);

}  // namespace live_test
