// The build's tree turned into the stored one in one depth-first pass, which keeps the order:
//  * empty leaves folded into their parents (node.h). Most leaves of an SAH kd-tree are empty (the
//    empty-space bonus cuts empty space off early: 58% of the bunny's leaves), and a ray that
//    enters one pays a node fetch and a branch only to learn that there is nothing there. Stored
//    as a flag in the parent, the empty side costs the parent's plane test alone;
//  * each leaf's entries moved behind it into the node array (pack_leaves.h);
//  * the entries renumbered to leaf order: the order in which the pass first meets each triangle,
//    in which the triangles are then stored (leaf_order.h).
// Each was measured in docs/kdtree.md. One pass instead of three, with no arrays in between: on
// the 1M grid with one thread it takes 24 ms, where the three took 4 + 8 + about 20 ms.
#pragma once

#include <cstdint>
#include <vector>

#include "kdtree/kdtree.h"

namespace kdt::detail {

struct FinishedTree {
  NodeArray nodes;                 ///< folded, with packed leaves (node.h)
  LargeVector<std::uint32_t> ids;  ///< input index of the triangle at each leaf-order place
};

/// The stored form of a tree built over `triangleCount` triangles, whose leaves hold offsets into
/// `indices`. Triangles in no leaf (the degenerate ones) take the last places, in input order, so
/// every id is kept. A function of the build's arrays alone, so it is the same for any build
/// thread count. Throws std::length_error if the node array outgrows the 30-bit links.
FinishedTree finishTree(const NodeArray& nodes, const LargeVector<std::uint32_t>& indices,
                        std::size_t triangleCount);

}  // namespace kdt::detail
