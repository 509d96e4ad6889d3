// Idle-priority threads that keep this process's CPUs from sleeping
// between camera frames (issue 15).
//
// At 30 fps the tracker works about 5 ms of every 33 and the cores sleep
// the rest. A frame that starts on sleeping cores takes 1.5-2 x as long as
// one that follows another at once, and every stage alike (upload, the
// kernels, clustering, decoding): it is the cores' wake-up (a virtual CPU's
// halt and resume, a physical one's deep idle state and clock ramp), not
// the tracker's work. Measured here (2-core VM, PoCL, one 2048 x 2048 /
// 64-robot frame after a 33 ms pause): 7.1-7.4 ms a frame, 4.1-4.2 ms with
// a spinning thread per core, 3.6-4.2 ms back to back.
//
// Each thread runs under SCHED_IDLE, which any other thread of any process
// preempts at once, so it only fills time the cores would sleep; it is
// pinned to one CPU of the process's affinity mask. The price is power (the
// cores never idle) and, on a core with SMT, a little of its sibling's
// issue slots.
#pragma once

#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace mrt::tools {

class CoreKeepAwake {
 public:
  // `threads` spinning threads, one per CPU of the affinity mask in turn;
  // 0 starts none. Where the system refuses SCHED_IDLE no thread spins
  // (error() says why): one at normal priority would take the tracker's
  // time.
  explicit CoreKeepAwake(int threads);
  ~CoreKeepAwake();
  CoreKeepAwake(const CoreKeepAwake &) = delete;
  CoreKeepAwake &operator=(const CoreKeepAwake &) = delete;

  // How many threads spin (after the constructor: those that got SCHED_IDLE).
  int spinning() const { return spinning_.load(); }
  const std::string &error() const { return error_; }

  // The CPUs this process may run on (sched_getaffinity), at least 1.
  static int available_cpus();

 private:
  void spin(int cpu);

  std::atomic<bool> stop_{false};
  std::atomic<int> spinning_{0};
  std::atomic<int> started_{0};
  std::atomic<bool> error_claimed_{false};
  std::string error_;
  std::vector<std::thread> threads_;
};

}  // namespace mrt::tools
