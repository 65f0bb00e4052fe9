// Leaf entries packed into the node array (see pack_leaves.h).
#include "pack_leaves.h"

#include <stdexcept>

namespace kdt::detail {

std::vector<std::uint64_t> packLeafEntries(const std::vector<std::uint64_t>& nodes,
                                           const std::vector<std::uint32_t>& indices) {
  std::vector<std::uint32_t> packedIndex(nodes.size());
  std::size_t words = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (words > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
    packedIndex[i] = static_cast<std::uint32_t>(words);
    const NodeView node{nodes[i]};
    words += node.isLeaf() ? leafWordCount(node.triangleCount()) : 1;
  }
  std::vector<std::uint64_t> packed(words, 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const NodeView node{nodes[i]};
    std::uint64_t* out = packed.data() + packedIndex[i];
    if (!node.isLeaf()) {
      *out = node.oneSided()
                 ? nodes[i]
                 : makeInterior(node.axis(), node.split(), packedIndex[node.aboveChild()]);
      continue;
    }
    const std::uint32_t count = node.triangleCount();
    *out = makeLeaf(count, 0);
    for (std::uint32_t k = 0; k < count; ++k) setLeafEntry(out, k, indices[node.indexOffset() + k]);
  }
  return packed;
}

}  // namespace kdt::detail
