#include "core_keep_awake.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace mrt::tools {
namespace {

// Iterations between looks at the stop flag: a few hundred microseconds,
// so that the destructor's join does not wait long.
constexpr int kSpinsPerCheck = 1 << 16;

std::vector<int> affinity_cpus() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

}  // namespace

int CoreKeepAwake::available_cpus() {
  const size_t n = affinity_cpus().size();
  return n > 0 ? static_cast<int>(n) : 1;
}

CoreKeepAwake::CoreKeepAwake(int threads) {
  if (threads <= 0) return;
  const std::vector<int> cpus = affinity_cpus();
  for (int i = 0; i < threads; ++i)
    threads_.emplace_back(&CoreKeepAwake::spin, this, cpus.empty() ? -1 : cpus[size_t(i) % cpus.size()]);
  // Until every thread has tried SCHED_IDLE, so that spinning() and
  // error() say how it went.
  while (started_.load() < threads) std::this_thread::yield();
}

CoreKeepAwake::~CoreKeepAwake() {
  stop_.store(true);
  for (std::thread &t : threads_) t.join();
}

void CoreKeepAwake::spin(int cpu) {
  sched_param idle{};
  const int rc = pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle);
  if (rc != 0) {
    // error_ is written by the first thread that fails, before it counts
    // itself started; the constructor reads it only after all have.
    if (!error_claimed_.exchange(true)) error_ = std::string("SCHED_IDLE refused: ") + std::strerror(rc);
    started_.fetch_add(1);
    return;
  }
  if (cpu >= 0) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    pthread_setaffinity_np(pthread_self(), sizeof one, &one);  // unpinned, it still spins somewhere
  }
  spinning_.fetch_add(1);
  started_.fetch_add(1);
  // A plain loop, not PAUSE: in a virtual machine a run of PAUSEs reads as
  // a spinning lock and makes the host deschedule the CPU (pause-loop
  // exiting), which is the sleep this is here to prevent.
  while (!stop_.load(std::memory_order_relaxed)) {
    volatile unsigned spins = 0;
    for (int i = 0; i < kSpinsPerCheck; ++i) spins = spins + 1;
  }
}

}  // namespace mrt::tools
