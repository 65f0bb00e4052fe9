#include "render/thread_pool.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace kdtrace {

int resolveThreadCount(int requested, int work) {
  int n = requested > 0 ? requested : int(std::thread::hardware_concurrency());
  return std::clamp(n, 1, std::max(1, work));
}

bool runPool(int count, int threads, const std::atomic<bool>* cancel,
             const std::function<void(int item, int worker)>& body) {
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto stopped = [&] {
    return failed.load(std::memory_order_relaxed) ||
           (cancel && cancel->load(std::memory_order_relaxed));
  };
  auto work = [&](int worker) {
    while (!stopped()) {
      const int item = next.fetch_add(1, std::memory_order_relaxed);
      if (item >= count) return;
      try {
        body(item, worker);
        done.fetch_add(1, std::memory_order_relaxed);
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return done.load() == count;
}

}  // namespace kdtrace
