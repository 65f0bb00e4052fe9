// The root node's binned split made straight from the triangles. The root's refs would be the
// usable triangles' own bounds, a 28-byte copy of each: writing that array first cost one page
// fault per 146 triangles, at about 10 µs each on the machines measured, and it was written
// serially before any thread could start. Here the bins are counted and the children's refs
// written from the triangles, by all of the build's threads, each on a piece of the input, in
// input order, so the result is the same as the serial partition's.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "binned_sah.h"
#include "task_pool.h"

namespace kdt::detail {

/// Which triangles the build uses, and how the build's threads share the root's work.
struct RootInput {
  const std::vector<Triangle>& tris;
  const std::vector<std::uint8_t>& usable;
  TaskPool* pool;  ///< null for one thread
  int parts;       ///< pieces of the input, one per thread
};

/// The binned split of the root, whose box is `box`, over its `n` usable triangles.
SplitChoice findRootSplit(const RootInput& in, std::size_t n, const Aabb& box,
                          const Config& config);

/// The root's refs (each usable triangle's bounds), in input order, at `out`.
void writeRootRefs(const RootInput& in, Ref* out);

/// The refs of the root's children under the split `s` (splitRef), the left child's at `left`
/// and the right child's at `right`, each in input order and with room for every usable
/// triangle. Returns the two counts.
std::pair<std::size_t, std::size_t> partitionRoot(const RootInput& in, const SplitChoice& s,
                                                  const Aabb& box, Ref* left, Ref* right);

}  // namespace kdt::detail
