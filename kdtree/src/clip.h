// "Perfect splits" (Havran's thesis, §4.5; Wald & Havran 2006, §4.3): a triangle that straddles a
// split plane is clipped to each child's box, and its events in the child come from the clipped
// polygon's bounds rather than from its own box.
#pragma once

#include "kdtree/geometry.h"

namespace kdt::detail {

/// The bounds of the part of `tri` inside `box` (empty if none). The polygon is clipped in double
/// precision and its bounds are rounded outward to float, then limited to `box`, so that rounding
/// can only make the result larger than the exact one, never lose a sliver of triangle.
Aabb clipTriangleBounds(const Triangle& tri, const Aabb& box);

}  // namespace kdt::detail
