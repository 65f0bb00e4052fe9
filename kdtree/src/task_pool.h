// The build's threads: a fixed set of workers and one queue of subtree jobs. A thread that waits
// for a job runs queued jobs meanwhile (newest first: its own, if no one has taken it), and idle
// workers take the oldest (the largest subtrees), so two threads share the work evenly even where
// the top splits are lopsided, which a fixed split of the threads at the root did not.
#pragma once

#include <atomic>
#include <condition_variable>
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

 private:
  void execute(Job& job);
  void workerLoop();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job*> queue_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace kdt::detail
