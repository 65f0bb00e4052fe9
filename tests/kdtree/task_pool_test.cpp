// The build's thread pool: the idle hint that lazy forks read, jobs run exactly once, failures
// kept.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "task_pool.h"

namespace kdt::detail {
namespace {

/// Waits up to five seconds for `condition`; the workers start and block on their own schedule.
template <typename Condition>
bool eventually(Condition condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::yield();
  }
  return true;
}

TEST(TaskPool, IdleThreadIsReportedUntilAJobIsQueued) {
  TaskPool pool(2);
  ASSERT_TRUE(eventually([&] { return pool.hasIdleThread(); })) << "the worker never waited";
  std::atomic<bool> release{false};
  TaskPool::Job job;
  job.run = [&] {
    while (!release.load()) std::this_thread::yield();
  };
  pool.submit(job);
  // Queued, or taken by the worker, which then runs it: no thread is free for a second job.
  EXPECT_FALSE(pool.hasIdleThread());
  release = true;
  pool.waitFor(job);
  EXPECT_TRUE(eventually([&] { return pool.hasIdleThread(); })) << "the worker did not return";
}

TEST(TaskPool, OneThreadPoolNeverReportsAnIdleThread) {
  TaskPool pool(1);
  EXPECT_FALSE(pool.hasIdleThread());
}

TEST(TaskPool, ParallelForOnThreadsVisitsEveryIndexOnce) {
  TaskPool pool(3);
  for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
    std::vector<std::atomic<int>> seen(n);
    parallelFor(&pool, 3, n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) ++seen[i];
    });
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i].load(), 1) << "n " << n << ", i " << i;
  }
}

TEST(TaskPool, FailureOfAJobOnAnotherThreadIsRethrown) {
  TaskPool pool(2);
  EXPECT_THROW(parallelFor(&pool, 2, 10,
                           [](std::size_t begin, std::size_t) {
                             if (begin != 0) throw std::runtime_error("piece failed");
                           }),
               std::runtime_error);
}

}  // namespace
}  // namespace kdt::detail
