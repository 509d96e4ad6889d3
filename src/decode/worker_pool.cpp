#include "decode/worker_pool.hpp"

#include <algorithm>

namespace mrt {
namespace decode {

WorkerPool::WorkerPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  workers_.reserve(static_cast<size_t>(threads - 1));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work_loop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::drain() {
  // Tasks are taken one by one: per-robot costs differ (rejects are cheap).
  try {
    for (size_t i; (i = next_.fetch_add(1)) < n_;) (*task_)(i);
  } catch (...) {
    std::lock_guard<std::mutex> lock(m_);
    if (!error_) error_ = std::current_exception();
    next_.store(n_);  // the others stop at their next task
  }
}

void WorkerPool::work_loop() {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(m_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain();
    {
      std::lock_guard<std::mutex> lock(m_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
}

void WorkerPool::run(size_t n, const std::function<void(size_t)>& task) {
  if (n == 0) return;
  std::lock_guard<std::mutex> turn(run_mutex_);
  // Few tasks: waking workers would cost more than it saves.
  const bool alone = workers_.empty() || n == 1;
  {
    std::lock_guard<std::mutex> lock(m_);
    task_ = &task;
    n_ = n;
    next_.store(0);
    error_ = nullptr;
    if (!alone) {
      busy_ = static_cast<int>(workers_.size());
      ++generation_;
    }
  }
  if (!alone) start_.notify_all();
  drain();
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, [&] { return busy_ == 0; });
    error = error_;
    task_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace decode
}  // namespace mrt
