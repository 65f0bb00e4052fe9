// Min-max binning of the SAH for the large upper nodes (Shevtsov, Soupikov & Kapustin, "Highly
// parallel fast KD-tree construction for interactive ray tracing of dynamic scenes", Eurographics
// 2007, §3): each triangle's (clipped) bounds drop its start into one of K bins and its end into
// another, so the counts N_L and N_R at the K − 1 bin boundaries come from one pass over the node's
// triangles in any order, without the sorted event lists of the exact sweep.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "clip.h"
#include "kdtree/kdtree.h"
#include "sah_sweep.h"

namespace kdt::detail {

/// A triangle's part in a node: its bounds clipped to the node's box.
struct Ref {
  Aabb box;
  std::uint32_t tri;
};

inline constexpr int kMaxBins = 256;

/// Per axis, how many triangles' bounds start and end in each of a node's bins.
class BinCounts {
 public:
  BinCounts(const Aabb& box, const Config& config);

  void add(const Aabb& b) {
    // The six bins in two vector operations (GCC and Clang vector extensions): the conversions
    // and clamps one at a time measured half of the binning's time.
    const Float4 lo = {b.lo.x, b.lo.y, b.lo.z, 0.0f}, hi = {b.hi.x, b.hi.y, b.hi.z, 0.0f};
    const Int4 s = bins4((lo - origin_) * scale4_), e = bins4((hi - origin_) * scale4_);
    for (int a = 0; a < 3; ++a) {
      ++starts_[a][s[a]];
      ++ends_[a][e[a]];
    }
  }
  /// Adds the counts of the same node's other triangles.
  void merge(const BinCounts& other);
  /// The cheapest bin boundary strictly inside the box for the node's `n` triangles (found is
  /// false when the box is flat on every axis). The counts are those of the bins, so the cost is
  /// an estimate; the split itself is exact.
  SplitChoice best(std::size_t n, const Config& config) const;

 private:
  using Float4 = float __attribute__((vector_size(16)));
  using Int4 = std::int32_t __attribute__((vector_size(16)));

  /// The bins of four scaled offsets; the clamp also catches a product rounding up to `bins` at
  /// the box's top.
  Int4 bins4(Float4 scaled) const {
    Int4 i = __builtin_convertvector(scaled, Int4);
    i = i < 0 ? Int4{} : i;
    return i > last_ ? last_ : i;
  }

  Aabb box_;
  int bins_;
  Float4 origin_, scale4_;  ///< per axis: the box's low corner and bins per unit length
  Int4 last_;
  std::array<std::uint32_t, kMaxBins> starts_[3]{}, ends_[3]{};
};

/// The binned split of the `n` refs at `refs` in `box`: BinCounts::best over their bounds.
SplitChoice findBinnedSplit(const Ref* refs, std::size_t n, const Aabb& box, const Config& config);

/// Where the split `s` of the node whose box is `box` puts a triangle whose bounds in the node are
/// `r`: a triangle whose bounds end at or below the plane goes left, one that starts at or above it
/// right, one in the plane to the side `s` chose, and a straddler is clipped to each child's box
/// (perfect splits) and goes where its clip is not empty. Calls left(ref) and right(ref) for the
/// child refs it makes.
template <typename Left, typename Right>
void splitRef(const Ref& r, const Triangle& tri, const SplitChoice& s, const Aabb& box, Left left,
              Right right) {
  const float lo = r.box.lo[s.axis], hi = r.box.hi[s.axis];
  if (lo == hi && lo == s.pos) {
    if (s.planarLeft)
      left(r);
    else
      right(r);
  } else if (hi <= s.pos) {
    left(r);
  } else if (lo >= s.pos) {
    right(r);
  } else {
    const SplitBounds b = clipTriangleBoundsSplit(tri, box, s.axis, s.pos);
    if (!b.left.empty()) left(Ref{b.left, r.tri});
    if (!b.right.empty()) right(Ref{b.right, r.tri});
  }
}

/// Distributes the `n` refs at `refs` to the children of the split (splitRef). The left child's
/// refs are written over `refs`, in order (each ref gives at most one, so none is overwritten
/// before it is read), the right child's at `right` (room for `n`). Returns the two counts.
std::pair<std::size_t, std::size_t> partitionRefs(Ref* refs, std::size_t n,
                                                  const std::vector<Triangle>& tris,
                                                  const SplitChoice& s, const Aabb& box,
                                                  Ref* right);

}  // namespace kdt::detail
