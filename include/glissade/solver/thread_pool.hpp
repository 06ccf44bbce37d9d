#pragma once
// A small persistent fork-join pool: size() - 1 worker threads started once by the constructor,
// plus the calling thread, which always takes part as thread 0.
//
// parallelFor(count, task) calls task(i, t) once for every i in [0, count), where t in
// [0, size()) identifies the executing thread (index per-thread workspaces with it), and returns
// when every call has finished. Indices are handed out dynamically, so which thread runs which
// index varies from call to call: tasks must write only to memory owned by their index (or by
// their thread) for results to be deterministic. Tasks must not throw and must not call
// parallelFor of the same pool.
//
// A call neither allocates nor creates threads (the task is passed by pointer, not copied into a
// std::function). With count <= 1 or size() == 1 the task runs inline on the caller.
// Workers sleep on a condition variable between calls. One caller at a time.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace glissade {

class ThreadPool {
 public:
  /// threads >= 1: the total including the caller. When the system refuses to start a thread
  /// (std::system_error: a process or memory limit), the pool keeps the threads already started
  /// and size() says how many there are; results do not depend on it (see above).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  template <class Task>
  void parallelFor(int count, Task& task) {
    if (count <= 0) return;
    if (count == 1 || workers_.empty()) {
      for (int i = 0; i < count; ++i) task(i, 0);
      return;
    }
    run(count, &invoke<Task>, &task);
  }

 private:
  using Trampoline = void (*)(void*, int, int);
  template <class Task>
  static void invoke(void* task, int i, int thread) {
    (*static_cast<Task*>(task))(i, thread);
  }

  void run(int count, Trampoline fn, void* context);
  void work(int thread);
  void workerLoop(int thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  std::uint64_t generation_ = 0;  // incremented per call (guarded by mutex_)
  int busyWorkers_ = 0;           // workers that have not finished the current call (mutex_)
  bool stop_ = false;             // (mutex_)
  Trampoline fn_ = nullptr;
  void* context_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};  // next index to hand out
};

}  // namespace glissade
