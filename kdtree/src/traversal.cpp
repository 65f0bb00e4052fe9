// Front-to-back stack traversal of pbrt-v3's KdTreeAccel::Intersect (PBRT 3rd ed., §4.4.3), made
// conservative: every ray/plane distance is widened by 2·gamma(3) of its magnitude, as pbrt-v4's
// Bounds3::IntersectP widens the far slab distance, so that a split-plane distance rounded the
// wrong way never culls the cell holding the hit. The cells' t-intervals only decide which nodes
// are visited; the triangle tests themselves use the query's [tMin, closest t so far].
#include <cmath>
#include <cstdint>
#include <limits>

#include "kdtree/kdtree.h"
#include "node.h"
#include "ray_clip.h"
#include "watertight4.h"

namespace kdt {
namespace {

using detail::clipToBox;
using detail::finite;
using detail::kStackSize;
using detail::kWiden;

/// Whether the ray has a subnormal direction component. Its float reciprocal overflows, so a
/// plane distance (split − o)·(1/d) would come out ±inf, or NaN for a ray starting on the plane,
/// where the ray meets the plane at a finite t: such rays compute plane distances in double.
bool hasSubnormalDirection(const Ray& ray) {
  using detail::subnormal;
  return subnormal(ray.dir.x) || subnormal(ray.dir.y) || subnormal(ray.dir.z);
}

/// Requests the cache line 64 bytes after `p`, which may lie past the end of the array: the
/// address is computed as an integer, since a pointer there would be undefined behaviour, and a
/// prefetch never faults.
inline void prefetchNextLine(const void* p) {
  __builtin_prefetch(reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(p) + 64));
}

template <typename Real>
struct StackEntry {
  std::uint32_t node;
  Real t0, t1;
};

/// The closest hit (AnyHit false) or the first hit found (AnyHit true) among the leaves' triangles.
/// Real is the type of the cells' t-intervals and plane distances: float, or double for a ray
/// with a subnormal direction component. (The float widening bound then covers double's smaller
/// rounding errors with room to spare.)
template <bool AnyHit, TriangleTest Test, typename Real>
Hit traverse(const detail::NodeArray& nodes, const detail::LeafTriangles& tris, const Aabb& bounds,
             const Ray& ray, float tMin, float tMax) {
  Hit hit;
  if (nodes.empty() || !finite(ray.org) || !finite(ray.dir) || !(tMin <= tMax)) return hit;
  if (ray.dir.x == 0.0f && ray.dir.y == 0.0f && ray.dir.z == 0.0f) return hit;
  // Plain arrays: indexing Vec3 by a run-time axis compiles to a chain of selects.
  const Real org[3] = {ray.org.x, ray.org.y, ray.org.z};
  const Real dir[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  const Real rcp[3] = {1 / dir[0], 1 / dir[1], 1 / dir[2]};
  Real t0 = tMin, t1 = tMax;
  if (!clipToBox(org, dir, rcp, bounds, t0, t1)) return hit;
  const WatertightRay wr(ray);
  float best = tMax;

  StackEntry<Real> stack[kStackSize];
  int top = 0;
  std::uint32_t index = 0;
  for (;;) {
    const detail::NodeView node{nodes[index]};
    if (!node.isLeaf()) {
      const int axis = node.axis();
      const Real split = node.split(), o = org[axis], d = dir[axis];
      // The child below is the next node, and so is the only child of a one-sided node (an
      // empty leaf folded into it, see node.h), whichever side that child is on.
      const bool hasBelow = node.hasBelow(), hasAbove = node.hasAbove();
      const std::uint32_t below = index + 1, above = node.oneSided() ? below : node.aboveChild();
      // The child above is usually far away: fetching it early measured ~10% faster on random
      // rays, and the line after it too (where its own child below and its leaf entries
      // continue) another 2–5% on random and 3–12% on shadow rays, at most 2% slower on primary
      // ones (docs/kdtree.md).
      __builtin_prefetch(&nodes[above]);
      prefetchNextLine(&nodes[above]);
      if (d == 0) {
        // Parallel to the plane: the ray stays on its side, or in the plane, where both sides
        // (and the planar triangles put on either) must be seen.
        const bool inBelow = o <= split && hasBelow, inAbove = o >= split && hasAbove;
        if (inBelow && inAbove) stack[top++] = {above, t0, t1};
        if (inBelow || inAbove) {
          index = inBelow ? below : above;
          continue;
        }
      } else {
        const Real tp = (split - o) * rcp[axis];
        const Real err = std::fabs(tp) * Real(kWiden);
        const Real tpLo = tp - err, tpHi = tp + err;
        // The ray is below the plane for t < tp when it moves up, above it when it moves down,
        // so the sign of d alone orders the children: this also holds for a ray starting on the
        // plane, whose first child is then seen on [t0, 0], where a planar triangle at t = 0
        // may lie.
        const bool belowFirst = d > 0;
        if (node.oneSided()) {
          // The only child is the next node; the ray sees it on the part of its interval on
          // that child's side, if any.
          if (belowFirst == hasBelow) {
            if (tpHi >= t0) {
              t1 = std::min(t1, tpHi);
              index = below;
              continue;
            }
          } else if (tpLo <= t1) {
            t0 = std::max(t0, tpLo);
            index = below;
            continue;
          }
        } else {
          // Branch-free: which children a ray visits is a coin toss to the branch predictor.
          // Narrowing a child's interval by the plane is the identity where the other child is
          // not visited for lying outside it, so the same updates serve every case; the entry
          // written above the stack top is live only when both are visited. (A one-sided node
          // branches instead: measured faster, docs/kdtree.md.)
          const std::uint32_t first = belowFirst ? below : above;
          const std::uint32_t second = belowFirst ? above : below;
          const bool visitFirst = tpHi >= t0, visitSecond = tpLo <= t1;
          stack[top] = {second, std::max(t0, tpLo), t1};
          top += visitFirst & visitSecond;
          index = visitFirst ? first : second;
          t1 = visitFirst ? std::min(t1, tpHi) : t1;
          continue;
        }
      }
    } else {
      // The entries follow the leaf word (node.h). The triangles are stored in leaf order, but a
      // triangle in several leaves lies next to the first only, and a 40-byte triangle may
      // straddle two lines: request them all before testing.
      const std::uint64_t* leaf = nodes.data() + index;
      const std::uint32_t n = node.triangleCount();
      for (std::uint32_t i = 0; i < n; ++i) __builtin_prefetch(&tris[detail::leafEntry(leaf, i)]);
      if constexpr (Test == TriangleTest::Watertight) {
        // Four at a time (watertight4.h).
        for (std::uint32_t i = 0; i < n; i += 4) {
          const detail::Group group = detail::leafGroup(leaf, tris, i, n);
          const detail::LaneHit lane =
              detail::intersectWatertight4<AnyHit>(wr, group, tMin, best, hit.prim);
          if (lane.lane < 0) continue;
          hit = {lane.t, lane.u, lane.v, group.id[lane.lane]};
          if constexpr (AnyHit) return hit;
          best = lane.t;
        }
      } else {
        for (std::uint32_t i = 0; i < n; ++i) {
          const detail::LeafTriangle& stored = tris[detail::leafEntry(leaf, i)];
          float t, u, v;
          if (!intersectMollerTrumbore(ray, stored.triangle, tMin, best, t, u, v)) continue;
          if (!hitPrecedes(t, stored.id, best, hit.prim)) continue;
          hit = {t, u, v, stored.id};
          if constexpr (AnyHit) return hit;
          best = t;
        }
      }
    }
    // Pop the next cell; those starting beyond the closest hit cannot hold a closer one.
    do {
      if (top == 0) return hit;
      --top;
    } while (stack[top].t0 > best);
    index = stack[top].node;
    t0 = stack[top].t0;
    t1 = stack[top].t1;
  }
}

template <bool AnyHit, TriangleTest Test>
Hit traverse(const detail::NodeArray& nodes, const detail::LeafTriangles& tris, const Aabb& bounds,
             const Ray& ray, float tMin, float tMax) {
  if (hasSubnormalDirection(ray))
    return traverse<AnyHit, Test, double>(nodes, tris, bounds, ray, tMin, tMax);
  return traverse<AnyHit, Test, float>(nodes, tris, bounds, ray, tMin, tMax);
}

}  // namespace

Hit KdTree::intersect(const Ray& ray, float tMin, float tMax) const {
  if (config_.triangleTest == TriangleTest::Watertight)
    return traverse<false, TriangleTest::Watertight>(nodes_, triangles_, bounds_, ray, tMin, tMax);
  return traverse<false, TriangleTest::MollerTrumbore>(nodes_, triangles_, bounds_, ray, tMin,
                                                       tMax);
}

bool KdTree::occluded(const Ray& ray, float tMin, float tMax) const {
  if (config_.triangleTest == TriangleTest::Watertight)
    return traverse<true, TriangleTest::Watertight>(nodes_, triangles_, bounds_, ray, tMin, tMax)
        .valid();
  return traverse<true, TriangleTest::MollerTrumbore>(nodes_, triangles_, bounds_, ray, tMin, tMax)
      .valid();
}

}  // namespace kdt
