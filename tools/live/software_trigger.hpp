// --trigger software: one thread that fires every camera's software trigger
// back to back, `frequency` times a second on the steady clock (deadlines
// fixed from the start, so a late round does not shift the ones after it),
// so every camera exposes at the same moment and the matcher finds whole
// arena frames.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "camera_channel.hpp"

namespace mrt::live {

class SoftwareTrigger {
 public:
  using Report = std::function<void(const std::string&)>;
  SoftwareTrigger(std::vector<CameraChannel*> cameras, double frequency, Report report);
  ~SoftwareTrigger();
  SoftwareTrigger(const SoftwareTrigger&) = delete;
  SoftwareTrigger& operator=(const SoftwareTrigger&) = delete;

  void start();
  void stop();
  // Rounds fired (each one trigger to every camera that was online), and
  // per camera the triggers it took and those that failed.
  uint64_t rounds() const { return rounds_; }
  std::vector<uint64_t> sent() const;
  std::vector<uint64_t> failed() const;
  // Rounds whose triggers went out later than one period after their
  // deadline (the host could not keep the rate).
  uint64_t late_rounds() const { return late_; }

 private:
  void run();
  const std::vector<CameraChannel*> cameras_;
  const double frequency_;
  Report report_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> rounds_{0}, late_{0};
  mutable std::mutex m_;
  std::vector<uint64_t> sent_, failed_;
  std::vector<std::string> last_error_;  // reported once per kind of failure
};

}  // namespace mrt::live
