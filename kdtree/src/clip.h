// "Perfect splits" (Havran's thesis, §4.5; Wald & Havran 2006, §4.3): a triangle that straddles a
// split plane is clipped to each child's box, and its events in the child come from the clipped
// polygon's bounds rather than from its own box.
#pragma once

#include "kdtree/geometry.h"

namespace kdt::detail {

/// The bounds of the part of `tri` inside `box` (empty if none); the build clips with
/// clipTriangleBoundsSplit, and the tests hold it to this. The polygon is clipped in double
/// precision and its bounds are rounded outward to float, then limited to `box`, so that rounding
/// can only make the result larger than the exact one, never lose a sliver of triangle.
Aabb clipTriangleBounds(const Triangle& tri, const Aabb& box);

/// The greatest float not above d, and the least float not below it, for finite d within the
/// float range.
float floatBelow(double d);
float floatAbove(double d);

struct SplitBounds {
  Aabb left, right;
};

/// The bounds of the parts of `tri` inside the two children of `box` split at `pos` on `axis`: the
/// polygon is clipped to `box` once for both and then cut by the split plane, where calling
/// clipTriangleBounds with each child's box clips to the shared planes twice. The parts are the
/// same; the planes come in another order, so a vertex's double may differ in its last bit, and
/// both results are rounded outward alike.
SplitBounds clipTriangleBoundsSplit(const Triangle& tri, const Aabb& box, int axis, float pos);

}  // namespace kdt::detail
