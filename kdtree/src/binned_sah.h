// Min-max binning of the SAH for the large upper nodes (Shevtsov, Soupikov & Kapustin, "Highly
// parallel fast KD-tree construction for interactive ray tracing of dynamic scenes", Eurographics
// 2007, §3): each triangle's (clipped) bounds drop its start into one of K bins and its end into
// another, so the counts N_L and N_R at the K − 1 bin boundaries come from one pass over the node's
// triangles in any order, without the sorted event lists of the exact sweep.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "kdtree/kdtree.h"
#include "sah_sweep.h"

namespace kdt::detail {

/// A triangle's part in a node: its bounds clipped to the node's box.
struct Ref {
  Aabb box;
  std::uint32_t tri;
};

/// The cheapest bin boundary strictly inside `box` (found is false when the box is flat on every
/// axis). The counts are those of the bins, so the cost is an estimate; the split itself is exact.
SplitChoice findBinnedSplit(const Ref* refs, std::size_t n, const Aabb& box, const Config& config);

/// Distributes the `n` refs at `refs` to the children of the split: a triangle whose bounds end at
/// or below the plane goes left, one that starts at or above it right, one in the plane to the side
/// `s` chose, and a straddler is clipped to each child's box (perfect splits) and goes where its
/// clip is not empty. The left child's refs are written over `refs`, in order (each ref gives at
/// most one, so none is overwritten before it is read), the right child's at `right` (room for
/// `n`). Returns the two counts.
std::pair<std::size_t, std::size_t> partitionRefs(Ref* refs, std::size_t n,
                                                  const std::vector<Triangle>& tris,
                                                  const SplitChoice& s, const Aabb& leftBox,
                                                  const Aabb& rightBox, Ref* right);

}  // namespace kdt::detail
