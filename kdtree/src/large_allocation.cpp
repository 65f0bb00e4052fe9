#include "kdtree/large_allocation.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace kdt::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

#if defined(__linux__) && defined(MADV_HUGEPAGE)
constexpr bool kAdviseHugePages = true;
#else
constexpr bool kAdviseHugePages = false;
#endif

bool huge(std::size_t bytes) {
  return kAdviseHugePages && bytes >= kHugePage;
}

}  // namespace

void* allocateLarge(std::size_t bytes) {
  if (!huge(bytes)) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* block = std::aligned_alloc(kHugePage, rounded);
  if (!block) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: where the kernel has transparent huge pages off, the block stays in 4 KiB pages.
  madvise(block, rounded, MADV_HUGEPAGE);
#endif
  return block;
}

void deallocateLarge(void* block, std::size_t bytes) noexcept {
  if (!huge(bytes)) {
    ::operator delete(block);
    return;
  }
  std::free(block);
}

}  // namespace kdt::detail
