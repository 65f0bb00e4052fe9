// Folding of empty leaves into one-sided parents (see fold_empty_leaves.h).
#include "fold_empty_leaves.h"

#include "node.h"

namespace kdt::detail {
namespace {

bool isEmptyLeaf(std::uint64_t word) {
  const NodeView n{word};
  return n.isLeaf() && n.triangleCount() == 0;
}

struct Folder {
  const std::vector<std::uint64_t>& in;
  std::vector<std::uint64_t> out;

  // Recursion depth is the tree's depth, which the build caps at 60.
  void emit(std::uint32_t index) {
    const NodeView node{in[index]};
    if (node.isLeaf()) {
      out.push_back(in[index]);
      return;
    }
    const std::uint32_t below = index + 1, above = node.aboveChild();
    const bool belowEmpty = isEmptyLeaf(in[below]), aboveEmpty = isEmptyLeaf(in[above]);
    if (belowEmpty && aboveEmpty) {
      // The build never splits a node without triangles, but a split whose triangles all fell
      // out of both children (empty clips) would give this: it is an empty leaf itself.
      out.push_back(makeLeaf(0, 0));
    } else if (belowEmpty || aboveEmpty) {
      out.push_back(
          makeOneSided(node.axis(), node.split(), belowEmpty ? kBelowIsEmpty : kAboveIsEmpty));
      emit(belowEmpty ? above : below);
    } else {
      const std::size_t self = out.size();
      out.push_back(0);
      emit(below);
      out[self] = makeInterior(node.axis(), node.split(), static_cast<std::uint32_t>(out.size()));
      emit(above);
    }
  }
};

}  // namespace

std::vector<std::uint64_t> foldEmptyLeaves(const std::vector<std::uint64_t>& nodes) {
  if (nodes.empty()) return {};
  Folder folder{nodes, {}};
  folder.out.reserve(nodes.size());
  folder.emit(0);
  return std::move(folder.out);
}

}  // namespace kdt::detail
