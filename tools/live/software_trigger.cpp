#include "software_trigger.hpp"

#include <algorithm>
#include <chrono>

namespace mrt::live {

SoftwareTrigger::SoftwareTrigger(std::vector<CameraChannel*> cameras, double frequency,
                                 Report report)
    : cameras_(std::move(cameras)),
      frequency_(frequency),
      report_(std::move(report)),
      sent_(cameras_.size(), 0),
      failed_(cameras_.size(), 0),
      last_error_(cameras_.size()) {}

SoftwareTrigger::~SoftwareTrigger() { stop(); }

void SoftwareTrigger::start() {
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void SoftwareTrigger::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::vector<uint64_t> SoftwareTrigger::sent() const {
  std::lock_guard<std::mutex> l(m_);
  return sent_;
}

std::vector<uint64_t> SoftwareTrigger::failed() const {
  std::lock_guard<std::mutex> l(m_);
  return failed_;
}

void SoftwareTrigger::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / frequency_));
  auto deadline = Clock::now();
  while (!stop_) {
    const auto now = Clock::now();
    if (now - deadline > period) {
      // Behind by more than a period: count it and start again from now
      // rather than fire a burst of catch-up triggers.
      ++late_;
      deadline = now;
    }
    for (size_t c = 0; c < cameras_.size(); ++c) {
      std::string error;
      const bool ok = cameras_[c]->software_trigger(error);
      std::string report;
      {
        std::lock_guard<std::mutex> l(m_);
        (ok ? sent_ : failed_)[c] += 1;
        if (!ok && error != last_error_[c] && error != "closed") report = error;
        last_error_[c] = ok ? "" : error;
      }
      if (!report.empty())
        report_("camera " + std::to_string(c) + " (" + cameras_[c]->id() + "): " + report);
    }
    ++rounds_;
    deadline += period;
    // Sleeps in short steps so stop() is answered within 50 ms at any rate.
    while (!stop_ && Clock::now() < deadline)
      std::this_thread::sleep_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(50)));
  }
}

}  // namespace mrt::live
