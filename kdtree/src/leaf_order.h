// The triangles stored in leaf order: the order in which a depth-first walk of the finished tree
// first meets each triangle, so that the triangles of one leaf, and of neighbouring leaves, lie
// next to each other in memory instead of wherever the caller put them.
#pragma once

#include <cstdint>
#include <vector>

#include "kdtree/kdtree.h"

namespace kdt::detail {

/// `triangles` in leaf order, each with its input index, and the entries of the packed leaves in
/// `nodes` (pack_leaves.h) rewritten to point into the result. Triangles in no leaf (the degenerate
/// ones) follow in input order, so every id is kept. A function of the node and index arrays alone,
/// so it is the same for any build thread count.
std::vector<LeafTriangle> permuteToLeafOrder(std::vector<std::uint64_t>& nodes,
                                             const std::vector<Triangle>& triangles);

}  // namespace kdt::detail
