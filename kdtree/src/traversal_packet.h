// Four coherent rays traced as one packet: one walk down the tree for all four, each node's plane
// tested for the four at once (Wald, Slusallek, Benthin & Wagner, "Interactive Rendering with
// Coherent Ray Tracing", Eurographics 2001). Used by the stream queries (traversal_stream.cpp)
// for groups of four rays that move the same way along every axis, such as a camera's rays
// through neighbouring pixels.
#pragma once

#include <cstdint>

#include "kdtree/kdtree.h"
#include "ray_clip.h"

namespace kdt::detail {

/// The direction's signs as three bits.
inline unsigned directionSigns(Vec3 d) {
  return static_cast<unsigned>(d.x > 0) | static_cast<unsigned>(d.y > 0) << 1 |
         static_cast<unsigned>(d.z > 0) << 2;
}

/// Whether the four queries at `q` can be traced as a packet: all four have the same direction
/// signs, so that every node orders its children alike for them, and each one takes the streams'
/// common path (needsSingleRayPath is false for it).
inline bool formsPacket(const RayQuery* q) {
  // The signs first, compared as codes with one branch: for incoherent rays whether two signs
  // agree is a coin toss, whether all twelve do almost never.
  const unsigned s0 = directionSigns(q[0].ray.dir);
  if (((s0 ^ directionSigns(q[1].ray.dir)) | (s0 ^ directionSigns(q[2].ray.dir)) |
       (s0 ^ directionSigns(q[3].ray.dir))) != 0)
    return false;
  for (int k = 0; k < 4; ++k)
    if (needsSingleRayPath(q[k].ray, q[k].tMin, q[k].tMax)) return false;
  return true;
}

/// The closest hits (AnyHit: whether each is blocked, as out[i].valid()) of the four queries at
/// `q`: the same answers as the single-ray queries, bit for bit. Each ray visits the cells its
/// own interval reaches, as in a stream's lane; the packet only shares the walk.
template <bool AnyHit>
void tracePacket(const NodeArray& nodes, const LeafTriangles& tris, const Aabb& bounds,
                 const RayQuery* q, Hit* out);

}  // namespace kdt::detail
