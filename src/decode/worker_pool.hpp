// Threads that stay alive between frames for the per-robot decoding: new
// threads per frame cost their start-up and cold per-thread scratch buffers
// (page faults) on every frame, which at 64 robots was a third of the decode.
#ifndef MRT_DECODE_WORKER_POOL_HPP
#define MRT_DECODE_WORKER_POOL_HPP

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mrt {
namespace decode {

class WorkerPool {
 public:
  // threads: 0 = hardware concurrency; the calling thread is one of them, so
  // threads - 1 workers are started.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls task(i) once for every i in [0, n), spread over the pool and the
  // calling thread, and returns when all have returned; an exception from a
  // task is rethrown here once all have stopped. Calls from several threads
  // take turns.
  void run(size_t n, const std::function<void(size_t)>& task);

 private:
  void work_loop();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex run_mutex_;  // one run at a time
  std::mutex m_;
  std::condition_variable start_, done_;
  const std::function<void(size_t)>* task_ = nullptr;
  size_t n_ = 0;
  std::atomic<size_t> next_{0};
  unsigned generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace decode
}  // namespace mrt

#endif
