// The capture time of each frame of an mrt-live recording (--record DIR):
// DIR/frames.jsonl holds, per frame, its source name and each camera's
// host_ns. mrt-replay --track times a recording's frames by them, as
// mrt-live --track did live (the newest camera's host capture time), and
// other inputs by frame / fps.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mrt::replay {

class CaptureTimes {
 public:
  // The recording the inputs belong to: inputs inside DIR (DIR/camN, or
  // DIR/arena) whose DIR holds frames.jsonl. nullopt when there is none;
  // nullopt and `error` set when frames.jsonl is there but unreadable or
  // holds a line without a source or capture time.
  static std::optional<CaptureTimes> of_inputs(const std::vector<std::string> &inputs, std::string &error);
  // Reads one frames.jsonl.
  static std::optional<CaptureTimes> read(const std::string &path, std::string &error);

  // Seconds on the host clock for `source`; nullopt when frames.jsonl has
  // no line for it.
  std::optional<double> seconds(const std::string &source) const;
  const std::string &path() const { return path_; }
  size_t size() const { return ns_.size(); }

 private:
  std::string path_;
  std::map<std::string, uint64_t> ns_;
};

}  // namespace mrt::replay
