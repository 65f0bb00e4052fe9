// Memory for the tree's large arrays (the build's stacks, the node array, the stored triangles):
// on Linux, blocks of 2 MiB and more are aligned to 2 MiB and marked for transparent huge pages
// (madvise MADV_HUGEPAGE), elsewhere and below that size they come from operator new. A build
// writes mostly fresh memory, and one page fault per 2 MiB instead of per 4 KiB made it about 10%
// faster (docs/kdtree.md, "Page faults and huge pages"). The system call stays in the .cpp file,
// so this header needs the standard library only.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace kdt::detail {

/// At least `bytes` bytes, aligned for any standard type; throws std::bad_alloc.
void* allocateLarge(std::size_t bytes);
/// Frees a block of allocateLarge(bytes), with the same `bytes`.
void deallocateLarge(void* block, std::size_t bytes) noexcept;

/// A standard allocator over allocateLarge.
template <typename T>
struct LargeAllocator {
  using value_type = T;

  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocateLarge(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { deallocateLarge(p, n * sizeof(T)); }

  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace kdt::detail
