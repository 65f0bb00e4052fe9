#include "event_sort.h"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace kdt::detail {
namespace {

/// Sorts four keys with the five compare-exchanges of the optimal network (Knuth, TAOCP vol. 3,
/// §5.3.4), as min and max: no branch.
void sortFour(Event* p) {
  std::uint64_t a = p[0].key, b = p[1].key, c = p[2].key, d = p[3].key;
  const auto exchange = [](std::uint64_t& x, std::uint64_t& y) {
    const std::uint64_t lo = std::min(x, y);
    y = std::max(x, y);
    x = lo;
  };
  exchange(a, b);
  exchange(c, d);
  exchange(a, c);
  exchange(b, d);
  exchange(b, c);
  p[0].key = a;
  p[1].key = b;
  p[2].key = c;
  p[3].key = d;
}

/// Merges the sorted runs a and b of `w` distinct keys each into `out`: step k writes the k-th
/// least key from the fronts and the k-th greatest from the backs. With equal run lengths and
/// distinct keys, neither end reads past its runs, so the loop needs no bounds checks, and its
/// two chains of loads are independent.
void parityMerge(const Event* a, const Event* b, std::size_t w, Event* out) {
  const Event* aBack = a + w - 1;
  const Event* bBack = b + w - 1;
  Event* front = out;
  Event* back = out + 2 * w - 1;
  for (std::size_t k = 0; k < w; ++k) {
    const std::uint64_t x = a->key, y = b->key;
    const bool takeB = y < x;
    front->key = takeB ? y : x;
    ++front;
    a += !takeB;
    b += takeB;
    const std::uint64_t xb = aBack->key, yb = bBack->key;
    const bool takeA = yb < xb;
    back->key = takeA ? xb : yb;
    --back;
    aBack -= takeA;
    bBack -= !takeA;
  }
}

}  // namespace

std::size_t sortScratchSize(std::size_t n) {
  return n > kMergeSortMax ? 0 : 2 * std::bit_ceil(std::max<std::size_t>(n, 4));
}

void sortEvents(Event* list, std::size_t n, Event* scratch) {
  if (n > kMergeSortMax) {
    std::sort(list, list + n);
    return;
  }
  if (n < 2) return;
  // The list is padded to a power of two with distinct keys above every event's, so that every
  // merge is of two runs of the same length.
  const std::size_t m = std::bit_ceil(std::max<std::size_t>(n, 4));
  Event* src = scratch;
  Event* dst = scratch + m;
  std::copy_n(list, n, src);
  for (std::size_t i = n; i < m; ++i) src[i].key = ~std::uint64_t{0} - (i - n);
  for (std::size_t i = 0; i < m; i += 4) sortFour(src + i);
  for (std::size_t w = 4; w < m; w *= 2) {
    for (std::size_t lo = 0; lo < m; lo += 2 * w) parityMerge(src + lo, src + lo + w, w, dst + lo);
    std::swap(src, dst);
  }
  std::copy_n(src, n, list);
}

}  // namespace kdt::detail
