// The leaves' entries moved into the node array, behind each leaf (layout in node.h): a ray that
// reaches a leaf then finds its entries in the leaf's own cache line or the next, instead of
// after a second dependent load from a separate index array. Measured in docs/kdtree.md.
#pragma once

#include <cstdint>
#include <vector>

#include "node.h"

namespace kdt::detail {

/// `nodes` (a folded tree whose leaves hold offsets into `indices`) with each leaf followed by its
/// entries and every child link moved accordingly. Depth-first order is kept. Throws
/// std::length_error if the packed array outgrows the node's 30-bit links.
std::vector<std::uint64_t> packLeafEntries(const std::vector<std::uint64_t>& nodes,
                                           const std::vector<std::uint32_t>& indices);

/// Calls visit(wordIndex) for each node of a packed array, in array (depth-first) order.
template <typename Visit>
void forEachPackedNode(const std::vector<std::uint64_t>& nodes, Visit visit) {
  for (std::size_t i = 0; i < nodes.size();) {
    const NodeView node{nodes[i]};
    visit(i);
    i += node.isLeaf() ? leafWordCount(node.triangleCount()) : 1;
  }
}

}  // namespace kdt::detail
