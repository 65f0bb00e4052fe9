// The one pass of finish_tree.h.
#include "finish_tree.h"

#include <stdexcept>

#include "node.h"

namespace kdt::detail {
namespace {

constexpr std::uint32_t kUnplaced = 0xFFFFFFFFu;

bool isEmptyLeaf(std::uint64_t word) {
  const NodeView n{word};
  return n.isLeaf() && n.triangleCount() == 0;
}

struct Finisher {
  const NodeArray& in;
  const LargeVector<std::uint32_t>& indices;
  FinishedTree tree;
  LargeVector<std::uint32_t> placeOf;  ///< leaf-order place of each input triangle
  std::uint32_t placed = 0;  ///< triangles placed so far (tree.ids has room for all, and one more)

  std::uint32_t here() const {
    if (tree.nodes.size() > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
    return static_cast<std::uint32_t>(tree.nodes.size());
  }

  // Recursion depth is the tree's depth, which the build caps at 60.
  void emit(std::uint32_t index) {
    const NodeView node{in[index]};
    if (node.isLeaf()) {
      emitLeaf(node);
      return;
    }
    const std::uint32_t below = index + 1, above = node.aboveChild();
    const bool belowEmpty = isEmptyLeaf(in[below]), aboveEmpty = isEmptyLeaf(in[above]);
    if (belowEmpty && aboveEmpty) {
      // The build never splits a node without triangles, but a split whose triangles all fell
      // out of both children (empty clips) would give this: it is an empty leaf itself.
      tree.nodes.push_back(makeLeaf(0, 0));
    } else if (belowEmpty || aboveEmpty) {
      tree.nodes.push_back(
          makeOneSided(node.axis(), node.split(), belowEmpty ? kBelowIsEmpty : kAboveIsEmpty));
      emit(belowEmpty ? above : below);
    } else {
      const std::size_t self = tree.nodes.size();
      tree.nodes.push_back(0);
      emit(below);
      tree.nodes[self] = makeInterior(node.axis(), node.split(), here());
      emit(above);
    }
  }

  void emitLeaf(NodeView node) {
    const std::uint32_t count = node.triangleCount();
    const std::size_t at = here();
    tree.nodes.resize(at + leafWordCount(count), 0);
    tree.nodes[at] = makeLeaf(count, 0);
    // Without a branch: whether a triangle is met for the first time is a coin toss (each is in
    // about two leaves), so every entry writes its id at the next free place, and only a first
    // meeting moves that place on.
    std::uint32_t* ids = tree.ids.data();
    std::uint32_t next = placed;
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint32_t id = indices[node.indexOffset() + k];
      const std::uint32_t known = placeOf[id];
      // All ones at a first meeting; GCC 12 compiles a plain select here to a branch.
      const std::uint32_t first = 0u - static_cast<std::uint32_t>(known == kUnplaced);
      const std::uint32_t place = (next & first) | (known & ~first);
      placeOf[id] = place;
      ids[next] = id;
      next += first & 1u;
      setLeafEntry(tree.nodes.data() + at, k, place);
    }
    placed = next;
  }
};

}  // namespace

FinishedTree finishTree(const NodeArray& nodes, const LargeVector<std::uint32_t>& indices,
                        std::size_t triangleCount) {
  Finisher f{nodes, indices, {}, LargeVector<std::uint32_t>(triangleCount, kUnplaced)};
  // One more than the triangles: a leaf's last entry writes its id one place ahead of the last
  // triangle placed.
  f.tree.ids.resize(triangleCount + 1);
  if (!nodes.empty()) {
    f.tree.nodes.reserve(nodes.size() + indices.size() / 2 + 1);
    f.emit(0);
  }
  for (std::uint32_t id = 0; id < triangleCount; ++id)
    if (f.placeOf[id] == kUnplaced) f.tree.ids[f.placed++] = id;
  f.tree.ids.resize(triangleCount);
  return std::move(f.tree);
}

}  // namespace kdt::detail
