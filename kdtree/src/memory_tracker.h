// Peak-memory accounting for the build: the working set (event lists and classification flags) is
// added and removed as it is allocated and freed, from any build thread.
#pragma once

#include <atomic>
#include <cstddef>

namespace kdt::detail {

class MemoryTracker {
 public:
  void add(std::size_t bytes) {
    const std::size_t now = current_.fetch_add(bytes) + bytes;
    std::size_t peak = peak_.load();
    while (now > peak && !peak_.compare_exchange_weak(peak, now)) {
    }
  }
  void remove(std::size_t bytes) { current_.fetch_sub(bytes); }
  std::size_t peak() const { return peak_.load(); }

 private:
  std::atomic<std::size_t> current_{0};
  std::atomic<std::size_t> peak_{0};
};

}  // namespace kdt::detail
