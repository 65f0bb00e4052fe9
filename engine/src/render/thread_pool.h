// The tile pool: workers take tile indices from one atomic counter until none are left, so fast
// tiles do not wait for slow ones (dynamic load balancing, no per-tile queue).
#pragma once

#include <atomic>
#include <functional>

namespace kdtrace {

/// Thread count to use: `requested`, or all hardware threads for 0, at most `work` items.
int resolveThreadCount(int requested, int work);

/// Runs body(item, worker) for every item in [0, count) on `threads` std::threads (worker in
/// [0, threads)); the calling thread waits. Stops handing out items once *cancel is set. The first
/// exception thrown by a body stops the pool and is rethrown here. Returns whether every item ran
/// (false when cancelled first).
bool runPool(int count, int threads, const std::atomic<bool>* cancel,
             const std::function<void(int item, int worker)>& body);

}  // namespace kdtrace
