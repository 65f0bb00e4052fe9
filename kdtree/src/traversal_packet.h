// Four coherent rays traced as one packet: one walk down the tree for all four, each node's plane
// tested for the four at once (Wald, Slusallek, Benthin & Wagner, "Interactive Rendering with
// Coherent Ray Tracing", Eurographics 2001). Used by the stream queries (traversal_stream.cpp)
// for groups of four rays that move the same way along every axis and stay close, such as a
// camera's rays through neighbouring pixels.
#pragma once

#include <algorithm>
#include <cstdint>

#include "kdtree/kdtree.h"
#include "ray_clip.h"

namespace kdt::detail {

/// The direction's signs as three bits.
inline unsigned directionSigns(Vec3 d) {
  return static_cast<unsigned>(d.x > 0) | static_cast<unsigned>(d.y > 0) << 1 |
         static_cast<unsigned>(d.z > 0) << 2;
}

/// How close four rays must stay to share a walk. A packet visits the union of its rays' cells, so
/// rays that part early cost more as a packet than as four lanes: octant-sorted random rays ran
/// at 0.64× (closest hit) and 0.52× (any hit), parallel rays from scattered origins at 0.62× and
/// 0.52× (docs/kdtree.md, "Packets"). A camera's rays through neighbouring pixels, and a mirror's
/// or a glass ball's reflections of them, pass both bounds.
struct PacketCoherence {
  /// cos² of the largest angle between the first ray's direction and another's (20°).
  float minCos2 = 0.8830222f;
  /// Square of the largest distance between the first ray's origin and another's.
  float maxOriginSpread2 = 0.0f;
};

/// Origins at most 1/16 of the box's largest side apart. The bound scales with the scene, so that
/// the same rays of a scaled scene form the same packets.
inline PacketCoherence packetCoherence(const Aabb& bounds) {
  const Vec3 e = bounds.hi - bounds.lo;
  const float side = std::max(e.x, std::max(e.y, e.z)) / 16.0f;
  PacketCoherence c;
  c.maxOriginSpread2 = side > 0.0f ? side * side : 0.0f;  // NaN-free for an empty box
  return c;
}

/// Whether the four queries at `q` can be traced as a packet: all four have the same direction
/// signs, so that every node orders its children alike for them, each one takes the streams'
/// common path (needsSingleRayPath is false for it), and they are coherent by `c`.
inline bool formsPacket(const RayQuery* q, const PacketCoherence& c) {
  // The signs first, compared as codes with one branch: for incoherent rays whether two signs
  // agree is a coin toss, whether all twelve do almost never.
  const unsigned s0 = directionSigns(q[0].ray.dir);
  if (((s0 ^ directionSigns(q[1].ray.dir)) | (s0 ^ directionSigns(q[2].ray.dir)) |
       (s0 ^ directionSigns(q[3].ray.dir))) != 0)
    return false;
  for (int k = 0; k < 4; ++k)
    if (needsSingleRayPath(q[k].ray, q[k].tMin, q[k].tMax)) return false;
  // Same signs make every dot product positive, so comparing squares compares the angles.
  const Vec3 d0 = q[0].ray.dir;
  const float d0Length2 = dot(d0, d0);
  for (int k = 1; k < 4; ++k) {
    const Vec3 dk = q[k].ray.dir;
    const float cosLength = dot(d0, dk);
    const Vec3 apart = q[k].ray.org - q[0].ray.org;
    if (!(cosLength * cosLength >= c.minCos2 * d0Length2 * dot(dk, dk)) ||
        !(dot(apart, apart) <= c.maxOriginSpread2))
      return false;
  }
  return true;
}

/// The closest hits (AnyHit: whether each is blocked, as out[i].valid()) of the four queries at
/// `q`: the same answers as the single-ray queries, bit for bit. Each ray visits the cells its
/// own interval reaches, as in a stream's lane; the packet only shares the walk.
template <bool AnyHit>
void tracePacket(const NodeArray& nodes, const LeafTriangles& tris, const Aabb& bounds,
                 const RayQuery* q, Hit* out);

}  // namespace kdt::detail
