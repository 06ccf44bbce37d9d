#include "glissade/solver/thread_pool.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <thread>
#include <vector>

#include "allocation_counter.hpp"

namespace glissade {
namespace {

TEST(ThreadPoolTest, RunsEveryIndexExactlyOnceOnAValidThread) {
  ThreadPool pool(3);
  ASSERT_EQ(pool.size(), 3);
  for (int repeat = 0; repeat < 200; ++repeat) {
    for (int count : {0, 1, 2, 3, 7, 64}) {
      std::vector<int> hits(count, 0);
      std::vector<int> thread(count, -1);
      auto task = [&](int i, int t) {
        ++hits[i];
        thread[i] = t;
      };
      pool.parallelFor(count, task);
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(hits[i], 1) << "index " << i << " of " << count;
        ASSERT_GE(thread[i], 0);
        ASSERT_LT(thread[i], 3);
      }
    }
  }
}

TEST(ThreadPoolTest, WorkersTakePart) {
  ThreadPool pool(2);
  std::vector<int> thread(32, -1);
  auto task = [&](int i, int t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    thread[i] = t;
  };
  pool.parallelFor(32, task);
  EXPECT_EQ(std::set<int>(thread.begin(), thread.end()), (std::set<int>{0, 1}));
}

TEST(ThreadPoolTest, SingleThreadRunsInlineOnTheCaller) {
  ThreadPool pool(1);
  const std::thread::id caller = std::this_thread::get_id();
  int calls = 0;
  auto task = [&](int, int t) {
    EXPECT_EQ(t, 0);
    EXPECT_EQ(std::this_thread::get_id(), caller);
    ++calls;
  };
  pool.parallelFor(10, task);
  EXPECT_EQ(calls, 10);
}

TEST(ThreadPoolTest, DispatchDoesNotAllocate) {
  ThreadPool pool(3);
  std::vector<double> out(100, 0.0);
  auto task = [&](int i, int) { out[i] = 2.0 * i; };
  glissade::testing::AllocationCounter counter;
  for (int repeat = 0; repeat < 10; ++repeat) pool.parallelFor(100, task);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(out[99], 198.0);
}

#if defined(__SANITIZE_ADDRESS__)
#define GLISSADE_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLISSADE_ADDRESS_SANITIZER 1
#endif
#endif

// The system refuses threads part way (here: an address-space limit leaves room
// for a few thread stacks only): the pool keeps the threads it started and
// still runs every index once.
TEST(ThreadPoolTest, KeepsTheThreadsItStartedWhenTheSystemRefusesMore) {
#ifdef GLISSADE_ADDRESS_SANITIZER
  GTEST_SKIP() << "an address-space limit and AddressSanitizer's shadow memory "
                  "do not mix";
#endif
  // Runs in a child process (the limit must not reach the other tests).
  const auto child = [] {
    long pages = 0;
    if (std::FILE *statm = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(statm, "%ld", &pages) != 1) pages = 0;
      std::fclose(statm);
    }
    const rlim_t room = static_cast<rlim_t>(pages) * 4096 + (64u << 20);  // about 8 stacks of 8 MiB
    const rlimit limit{room, room};
    if (pages == 0 || setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(3);
    ThreadPool pool(256);
    std::vector<int> hits(1000, 0);
    auto task = [&](int i, int) { ++hits[i]; };
    pool.parallelFor(1000, task);
    bool once = true;
    for (int h : hits) once = once && h == 1;
    std::_Exit(pool.size() >= 1 && pool.size() < 256 && once ? 0 : 1);
  };
  EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

TEST(ThreadPoolTest, RejectsZeroThreads) { EXPECT_THROW(ThreadPool(0), std::invalid_argument); }

}  // namespace
}  // namespace glissade
