#include "task_pool.h"

namespace kdt::detail {

TaskPool::TaskPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

TaskPool::~TaskPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void TaskPool::submit(Job& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(&job);
    queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
  }
  changed_.notify_all();
}

void TaskPool::execute(Job& job) {
  try {
    job.run();
  } catch (...) {
    job.failure = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job.done = true;
  }
  changed_.notify_all();
}

void TaskPool::waitFor(Job& job) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!job.done) {
    if (queue_.empty()) {
      waiting_.fetch_add(1, std::memory_order_relaxed);
      changed_.wait(lock);
      waiting_.fetch_sub(1, std::memory_order_relaxed);
      continue;
    }
    Job* next = queue_.back();
    queue_.pop_back();
    queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
    lock.unlock();
    execute(*next);
    lock.lock();
  }
}

void TaskPool::workerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    if (queue_.empty() && !stopping_) {
      waiting_.fetch_add(1, std::memory_order_relaxed);
      changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      waiting_.fetch_sub(1, std::memory_order_relaxed);
    }
    if (queue_.empty()) return;  // stopping, and nothing is left to run
    Job* next = queue_.front();
    queue_.pop_front();
    queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
    lock.unlock();
    execute(*next);
    lock.lock();
  }
}

}  // namespace kdt::detail
