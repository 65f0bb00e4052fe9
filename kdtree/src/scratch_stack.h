// A build thread's working memory as a stack: a node pushes its children's data and pops it when
// both are built, so the build allocates nothing per node. The memory is taken from the allocator
// without being written, so pages the stack never reaches are never touched, and the working set
// reported to the MemoryTracker is what the stack has reached, not what it has reserved.
#pragma once

#include <algorithm>
#include <cstddef>

#include "kdtree/large_allocation.h"
#include "memory_tracker.h"

namespace kdt::detail {

/// T must be trivially copyable (it is copied as bytes when the stack grows).
template <typename T>
class ScratchStack {
 public:
  ScratchStack(std::size_t capacity, MemoryTracker& memory)
      : data_(LargeAllocator<T>().allocate(capacity)), capacity_(capacity), memory_(memory) {}
  ~ScratchStack() {
    LargeAllocator<T>().deallocate(data_, capacity_);
    memory_.remove(reached_ * sizeof(T));
  }
  ScratchStack(const ScratchStack&) = delete;
  ScratchStack& operator=(const ScratchStack&) = delete;

  /// Pushes room for `n` elements; returns its offset. Offsets stay valid when the stack grows,
  /// pointers do not.
  std::size_t push(std::size_t n) {
    const std::size_t at = top;
    top += n;
    if (top > capacity_) grow(at);
    if (top > reached_) {
      memory_.add((top - reached_) * sizeof(T));
      reached_ = top;
    }
    return at;
  }
  T* at(std::size_t offset) { return data_ + offset; }
  const T* at(std::size_t offset) const { return data_ + offset; }

  std::size_t top = 0;  ///< set back to an earlier value to pop

 private:
  /// Moves the `used` elements below the new room to a larger block.
  void grow(std::size_t used) {
    const std::size_t capacity = std::max(top, 2 * capacity_);
    T* moved = LargeAllocator<T>().allocate(capacity);
    std::copy_n(data_, used, moved);
    LargeAllocator<T>().deallocate(data_, capacity_);
    data_ = moved;
    capacity_ = capacity;
  }

  T* data_;
  std::size_t capacity_;
  std::size_t reached_ = 0;
  MemoryTracker& memory_;
};

}  // namespace kdt::detail
