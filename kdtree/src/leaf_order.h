// The triangles stored in leaf order: the order in which a depth-first walk of the finished tree
// first meets each triangle (finish_tree.h), so that the triangles of one leaf, and of
// neighbouring leaves, lie next to each other in memory instead of wherever the caller put them.
#pragma once

#include <cstdint>
#include <vector>

#include "kdtree/kdtree.h"
#include "task_pool.h"

namespace kdt::detail {

/// `triangles[ids[i]]` with its id at place i, copied by the caller's thread and those of `pool`
/// (null for one thread), `threads` in all.
LeafTriangles gatherInLeafOrder(const LargeVector<std::uint32_t>& ids,
                                const std::vector<Triangle>& triangles, TaskPool* pool,
                                int threads);

}  // namespace kdt::detail
