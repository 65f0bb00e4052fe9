// Leaf order of the triangles (see leaf_order.h); why, and what it measured, in docs/kdtree.md.
#include "leaf_order.h"

namespace kdt::detail {

LeafTriangles gatherInLeafOrder(const LargeVector<std::uint32_t>& ids,
                                const std::vector<Triangle>& triangles, TaskPool* pool,
                                int threads) {
  // resize() writes nothing (NoInitAllocator), so each thread first touches the part it fills:
  // on this machine a page fault costs about 10 µs, and the 40 MB of 1M triangles take 10,000.
  LeafTriangles stored;
  stored.resize(ids.size());
  parallelFor(pool, threads, ids.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) stored[i] = {triangles[ids[i]], ids[i]};
  });
  return stored;
}

}  // namespace kdt::detail
