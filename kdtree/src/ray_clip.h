// What the traversals (traversal.cpp, traversal_stream.cpp, traversal_packet.cpp) share: the
// finiteness check, the widening of ray/plane distances and the clip of a ray to the tree's box,
// which must agree bit for bit so that a ray visits the same cells whichever traversal takes it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "kdtree/geometry.h"

namespace kdt::detail {

/// Every ray/plane distance is widened by 2·gamma(3) of its magnitude (pbrt-v4's
/// Bounds3::IntersectP widens the far slab distance so), so that a distance rounded the wrong way
/// never culls the cell holding the hit.
inline constexpr float kUnitRoundoff = std::numeric_limits<float>::epsilon() * 0.5f;
inline constexpr float kWiden = 2 * (3 * kUnitRoundoff / (1 - 3 * kUnitRoundoff));
/// Traversal stack entries: deeper than the build's depth cap (see build_sah.cpp).
inline constexpr int kStackSize = 64;

/// Whether all three components are finite: a ray with a NaN or infinite origin or direction is a
/// miss before anything else is done.
inline bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Whether traversal.cpp's special paths may be needed: a direction component that is zero (the
/// ray parallel to a split plane) or subnormal (plane distances in double), or anything the
/// single-ray query rejects. The stream and packet traversals leave such rays to it.
inline bool needsSingleRayPath(const Ray& ray, float tMin, float tMax) {
  const auto zeroOrSubnormal = [](float d) {
    return !(std::fabs(d) >= std::numeric_limits<float>::min());
  };
  return !finite(ray.org) || !finite(ray.dir) || !(tMin <= tMax) || zeroOrSubnormal(ray.dir.x) ||
         zeroOrSubnormal(ray.dir.y) || zeroOrSubnormal(ray.dir.z);
}

/// Clips the ray to the box. Axes along which the ray does not move are tested by position, so
/// that 0·inf never turns into NaN. Min and max instead of a swap and an early exit: which slab
/// distance is nearer is a coin toss to the branch predictor.
template <typename Real>
inline bool clipToBox(const Real org[3], const Real dir[3], const Real rcp[3], const Aabb& box,
                      Real& t0, Real& t1) {
  const Real lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0) {
      if (org[a] < lo[a] || org[a] > hi[a]) return false;
      continue;
    }
    const Real tLo = (lo[a] - org[a]) * rcp[a], tHi = (hi[a] - org[a]) * rcp[a];
    const Real tn = std::min(tLo, tHi), tf = std::max(tLo, tHi);
    t0 = std::max(t0, tn - std::fabs(tn) * Real(kWiden));
    t1 = std::min(t1, tf + std::fabs(tf) * Real(kWiden));
  }
  return t0 <= t1;
}

}  // namespace kdt::detail
