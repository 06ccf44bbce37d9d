#include "glissade/solver/thread_pool.hpp"

#include <stdexcept>
#include <system_error>

namespace glissade {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("ThreadPool: threads must be >= 1");
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) {
    try {
      workers_.emplace_back([this, t] { workerLoop(t); });
    } catch (const std::system_error&) {  // no more threads on this system: run with those started
      break;
    }
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ThreadPool::work(int thread) {
  for (int i = next_.fetch_add(1, std::memory_order_relaxed); i < count_;
       i = next_.fetch_add(1, std::memory_order_relaxed))
    fn_(context_, i, thread);
}

void ThreadPool::run(int count, Trampoline fn, void* context) {
  {
    // The job is published under the mutex; workers read it after acquiring the same mutex.
    std::lock_guard<std::mutex> lock(mutex_);
    fn_ = fn;
    context_ = context;
    count_ = count;
    next_.store(0, std::memory_order_relaxed);
    busyWorkers_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  wake_.notify_all();
  work(0);
  // Each worker decrements busyWorkers_ under the mutex after its last task: acquiring the mutex
  // here makes all their writes visible to the caller.
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return busyWorkers_ == 0; });
}

void ThreadPool::workerLoop(int thread) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    work(thread);
    bool last;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --busyWorkers_ == 0;
    }
    if (last) finished_.notify_one();
  }
}

}  // namespace glissade
