// The 8-byte node of pbrt-v3's KdTreeAccel (Pharr, Jakob & Humphreys, "Physically Based Rendering",
// 3rd ed., §4.4.1), packed into one std::uint64_t so that KdTree's node array is plain data.
// Low 32 bits: 2 flag bits (0, 1, 2 = split axis, 3 = leaf) and 30 bits of payload (the index of
// the child above the split for interior nodes, the triangle count for leaves). High 32 bits: the
// split position (interior) or the offset of the leaf's first entry in the index array (leaf). The
// child below the split is always the next node, so it needs no index.
//
// An interior node one of whose children is an empty leaf stores that leaf as a flag instead of a
// node (kdtree/src/finish_tree.h): its only child is then the next node, whichever side it
// is on, and the payload says which side is empty. Payloads 0 and 1 are free for this because a
// real child above is never node 0 or 1 (it follows the root and the child below).
//
// In the finished tree a leaf's entries (indices into the stored triangles) follow the leaf in the
// node array (kdtree/src/pack_leaves.h): the first in the leaf word's high half, where the build's
// leaves hold an offset into a separate index array, the rest two to a word, low half first. So the
// entries arrive with the leaf's own cache line, one dependent load sooner than from an array of
// their own. Walks that step through the array word by word skip leafWordCount() words per leaf.
#pragma once

#include <bit>
#include <cstdint>

namespace kdt::detail {

inline constexpr std::uint32_t kLeafFlag = 3;
inline constexpr std::uint32_t kMaxPayload = (1u << 30) - 1;
inline constexpr std::uint32_t kAboveIsEmpty = 0;  ///< payload of a node whose child above is empty
inline constexpr std::uint32_t kBelowIsEmpty = 1;  ///< payload of a node whose child below is empty

struct NodeView {
  std::uint64_t word;

  bool isLeaf() const { return (word & 3u) == kLeafFlag; }
  int axis() const { return static_cast<int>(word & 3u); }
  std::uint32_t payload() const { return static_cast<std::uint32_t>(word) >> 2; }
  std::uint32_t aboveChild() const { return payload(); }
  /// Interior nodes: whether one child is a folded empty leaf, and which.
  bool oneSided() const { return payload() <= kBelowIsEmpty; }
  bool hasBelow() const { return payload() != kBelowIsEmpty; }
  bool hasAbove() const { return payload() != kAboveIsEmpty; }
  std::uint32_t triangleCount() const { return payload(); }
  std::uint32_t indexOffset() const { return static_cast<std::uint32_t>(word >> 32); }
  float split() const { return std::bit_cast<float>(static_cast<std::uint32_t>(word >> 32)); }
};

/// Words a packed leaf with `count` entries takes, itself included.
inline std::uint32_t leafWordCount(std::uint32_t count) {
  return 1 + count / 2;
}

/// Entry i of the packed leaf at `leaf`.
inline std::uint32_t leafEntry(const std::uint64_t* leaf, std::uint32_t i) {
  const std::uint32_t half = i + 1;
  return static_cast<std::uint32_t>(leaf[half / 2] >> (32 * (half % 2)));
}

inline void setLeafEntry(std::uint64_t* leaf, std::uint32_t i, std::uint32_t entry) {
  const std::uint32_t half = i + 1, shift = 32 * (half % 2);
  std::uint64_t& word = leaf[half / 2];
  word = (word & ~(std::uint64_t{0xFFFFFFFFu} << shift)) | (std::uint64_t{entry} << shift);
}

inline std::uint64_t makeLeaf(std::uint32_t count, std::uint32_t offset) {
  return (std::uint64_t{offset} << 32) | (std::uint64_t{count} << 2) | kLeafFlag;
}

inline std::uint64_t makeInterior(int axis, float split, std::uint32_t aboveChild) {
  return (std::uint64_t{std::bit_cast<std::uint32_t>(split)} << 32) |
         (std::uint64_t{aboveChild} << 2) | static_cast<std::uint32_t>(axis);
}

/// An interior node whose only child, the next node, lies on the side that `emptySide` does not
/// name (kAboveIsEmpty or kBelowIsEmpty).
inline std::uint64_t makeOneSided(int axis, float split, std::uint32_t emptySide) {
  return makeInterior(axis, split, emptySide);
}

/// Moves an interior node's child link or a leaf's index offset when a subtree built on its own is
/// appended behind `nodeBase` nodes and `indexBase` indices. For the build's trees only (before
/// folding and packing).
inline std::uint64_t relocate(std::uint64_t word, std::uint32_t nodeBase, std::uint32_t indexBase) {
  const NodeView n{word};
  if (n.isLeaf()) return makeLeaf(n.triangleCount(), n.indexOffset() + indexBase);
  return makeInterior(n.axis(), n.split(), n.aboveChild() + nodeBase);
}

}  // namespace kdt::detail
