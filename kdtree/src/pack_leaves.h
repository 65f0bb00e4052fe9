// The leaves' entries moved into the node array, behind each leaf (layout in node.h): a ray that
// reaches a leaf then finds its entries in the leaf's own cache line or the next, instead of
// after a second dependent load from a separate index array. Measured in docs/kdtree.md; the
// packing itself is done by finish_tree.h.
#pragma once

#include <cstdint>
#include <vector>

#include "kdtree/kdtree.h"
#include "node.h"

namespace kdt::detail {

/// Calls visit(wordIndex) for each node of a packed array, in array (depth-first) order.
template <typename Visit>
void forEachPackedNode(const NodeArray& nodes, Visit visit) {
  for (std::size_t i = 0; i < nodes.size();) {
    const NodeView node{nodes[i]};
    visit(i);
    i += node.isLeaf() ? leafWordCount(node.triangleCount()) : 1;
  }
}

}  // namespace kdt::detail
