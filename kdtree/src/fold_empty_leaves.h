// Empty leaves folded into their parents. Most leaves of an SAH kd-tree are empty (the empty-space
// bonus cuts empty space off early: 58% of the bunny's leaves), and a ray that enters one pays a
// node fetch and a branch only to learn that there is nothing there. Stored as a flag in the
// parent (node.h), the empty side costs the parent's plane test alone, and the node array shrinks
// by the number of empty leaves. Measured in docs/kdtree.md.
#pragma once

#include <cstdint>
#include <vector>

namespace kdt::detail {

/// The same tree with every empty leaf that has a non-empty sibling folded into the parent as a
/// one-sided node. Depth-first order is kept, so leaves and their index ranges appear in the same
/// order. A function of the node array alone, so it is the same for any build thread count.
std::vector<std::uint64_t> foldEmptyLeaves(const std::vector<std::uint64_t>& nodes);

}  // namespace kdt::detail
