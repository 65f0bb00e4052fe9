// Leaf order of the triangles (see leaf_order.h); why, and what it measured, in docs/kdtree.md.
#include "leaf_order.h"

#include "pack_leaves.h"

namespace kdt::detail {

std::vector<LeafTriangle> permuteToLeafOrder(std::vector<std::uint64_t>& nodes,
                                             const std::vector<Triangle>& triangles) {
  constexpr std::uint32_t kUnplaced = 0xFFFFFFFFu;
  const auto n = static_cast<std::uint32_t>(triangles.size());
  std::vector<std::uint32_t> placeOf(n, kUnplaced);
  std::vector<std::uint32_t> ids;
  ids.reserve(n);
  // The node array is in depth-first order (the child below a split is the next node, and
  // subtrees built on their own threads are appended in the same order), so walking it in
  // sequence is the depth-first walk.
  forEachPackedNode(nodes, [&](std::size_t index) {
    const NodeView node{nodes[index]};
    if (!node.isLeaf()) return;
    std::uint64_t* leaf = nodes.data() + index;
    for (std::uint32_t i = 0; i < node.triangleCount(); ++i) {
      std::uint32_t& place = placeOf[leafEntry(leaf, i)];
      if (place == kUnplaced) {
        place = static_cast<std::uint32_t>(ids.size());
        ids.push_back(leafEntry(leaf, i));
      }
      setLeafEntry(leaf, i, place);
    }
  });
  for (std::uint32_t id = 0; id < n; ++id)
    if (placeOf[id] == kUnplaced) ids.push_back(id);
  std::vector<LeafTriangle> permuted;
  permuted.reserve(n);
  for (const std::uint32_t id : ids) permuted.push_back({triangles[id], id});
  return permuted;
}

}  // namespace kdt::detail
