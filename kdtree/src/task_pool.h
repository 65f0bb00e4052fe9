// The build's threads: a fixed set of workers and one queue of subtree jobs. A thread that waits
// for a job runs queued jobs meanwhile (newest first: its own, if no one has taken it), and idle
// workers take the oldest (the largest subtrees), so two threads share the work evenly even where
// the top splits are lopsided, which a fixed split of the threads at the root did not.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace kdt::detail {

class TaskPool {
 public:
  struct Job {
    std::function<void()> run;
    bool done = false;  ///< guarded by the pool's mutex
    std::exception_ptr failure;
  };

  /// Starts `threads` − 1 workers; the caller's thread is the last one.
  explicit TaskPool(int threads);
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  /// Queues `job`, which must outlive the waitFor that follows.
  void submit(Job& job);
  /// Returns when `job` has run, running queued jobs meanwhile. Does not rethrow its failure.
  void waitFor(Job& job);
  /// Whether more threads wait with nothing to run than there are queued jobs: a job submitted
  /// now would start at once. A hint, read without the lock, so it may be stale; the queue's
  /// count is read first, so that a job taken since is seen with its taker no longer waiting.
  bool hasIdleThread() const {
    const int queued = queued_.load(std::memory_order_acquire);
    return waiting_.load(std::memory_order_relaxed) > queued;
  }

 private:
  void execute(Job& job);
  void workerLoop();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job*> queue_;
  bool stopping_ = false;
  /// Mirrors, for hasIdleThread, of the threads blocked on `changed_` with an empty queue and of
  /// queue_.size(); written under the mutex.
  std::atomic<int> waiting_{0};
  std::atomic<int> queued_{0};
  std::vector<std::thread> workers_;
};

/// Where part k of [0, n) cut into `parts` contiguous parts begins (k = parts: n).
inline std::size_t partBegin(std::size_t n, int parts, std::size_t k) {
  return n * k / static_cast<std::size_t>(parts);
}

/// Runs `body(begin, end)` on `parts` contiguous pieces of [0, n): the first on the calling thread,
/// the others as jobs of `pool` (all on the calling thread where `pool` is null). Rethrows the
/// first failure once every piece has ended.
template <typename Body>
void parallelFor(TaskPool* pool, int parts, std::size_t n, const Body& body) {
  if (pool == nullptr || parts < 2) {
    body(std::size_t{0}, n);
    return;
  }
  const auto bound = [&](int k) { return partBegin(n, parts, static_cast<std::size_t>(k)); };
  std::vector<TaskPool::Job> jobs(static_cast<std::size_t>(parts - 1));
  for (int k = 1; k < parts; ++k) {
    jobs[k - 1].run = [&body, begin = bound(k), end = bound(k + 1)] { body(begin, end); };
    pool->submit(jobs[k - 1]);
  }
  std::exception_ptr failure;
  try {
    body(std::size_t{0}, bound(1));
  } catch (...) {
    failure = std::current_exception();
  }
  for (TaskPool::Job& job : jobs) {
    pool->waitFor(job);
    if (!failure) failure = job.failure;
  }
  if (failure) std::rethrow_exception(failure);
}

/// Runs body(k) for k = 0 .. parts − 1, part k on the calling thread or as a job of `pool`, for
/// work whose parts are known by number (partBegin) rather than by range.
template <typename Body>
void forEachPart(TaskPool* pool, int parts, const Body& body) {
  parallelFor(pool, parts, static_cast<std::size_t>(parts),
              [&](std::size_t first, std::size_t last) {
                for (std::size_t k = first; k < last; ++k) body(k);
              });
}

}  // namespace kdt::detail
