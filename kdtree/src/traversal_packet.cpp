// The packet traversal of traversal_packet.h. Each ray of the packet keeps its own interval and
// its own closest hit; a node is visited while any ray still needs it (Wald et al. 2001, §4), and a
// ray takes part in a cell only where its own interval reaches the cell, with the widened plane
// distances of traversal.cpp. So each ray tests the triangles of the cells a stream's lane would
// visit for it, and its answer is the same bits.
#include "traversal_packet.h"

#include <algorithm>
#include <cmath>

#include "node.h"
#include "ray_clip.h"
#include "watertight4.h"

namespace kdt::detail {
namespace {

// std::min and std::max lane by lane, down to which operand a NaN gives back.
Float4 min4(Float4 a, Float4 b) {
  return b < a ? b : a;
}
Float4 max4(Float4 a, Float4 b) {
  return a < b ? b : a;
}

/// A cell still to visit: for each ray its interval, and whether it takes part.
struct PacketEntry {
  Float4 t0, t1;
  Int4 active;
  std::uint32_t node;
};

template <bool AnyHit>
class Packet {
 public:
  Packet(const NodeArray& nodes, const LeafTriangles& tris, const RayQuery* q)
      : nodes_(nodes),
        tris_(tris),
        wr_{WatertightRay(q[0].ray), WatertightRay(q[1].ray), WatertightRay(q[2].ray),
            WatertightRay(q[3].ray)} {
    for (int k = 0; k < 4; ++k) {
      tMin_[k] = q[k].tMin;
      best_[k] = q[k].tMax;
    }
  }

  void trace(const Aabb& bounds, const RayQuery* q, Hit* out) {
    Float4 t0, t1;
    Int4 active = {};
    for (int k = 0; k < 4; ++k) {
      const Ray& ray = q[k].ray;
      const float org[3] = {ray.org.x, ray.org.y, ray.org.z};
      const float dir[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
      float rcp[3], lo = q[k].tMin, hi = q[k].tMax;
      for (int a = 0; a < 3; ++a) {
        rcp[a] = 1 / dir[a];
        org_[a][k] = org[a];
        rcp_[a][k] = rcp[a];
      }
      active[k] = clipToBox(org, dir, rcp, bounds, lo, hi) ? -1 : 0;
      t0[k] = lo;
      t1[k] = hi;
    }
    for (int a = 0; a < 3; ++a) belowFirst_[a] = q[0].ray.dir[a] > 0;
    if (anyLane(active)) walk(t0, t1, active);
    for (int k = 0; k < 4; ++k) out[k] = hit_[k];
  }

 private:
  void walk(Float4 t0, Float4 t1, Int4 active) {
    PacketEntry stack[kStackSize];
    int top = 0;
    std::uint32_t index = 0;
    for (;;) {
      const NodeView node{nodes_[index]};
      if (!node.isLeaf()) {
        const int axis = node.axis();
        const std::uint32_t payload = node.payload();
        const std::uint32_t below = index + 1, above = node.oneSided() ? below : payload;
        __builtin_prefetch(&nodes_[above]);
        const Float4 tp = (node.split() - org_[axis]) * rcp_[axis];
        const Float4 err = abs4(tp) * kWiden;
        const Float4 tpLo = tp - err, tpHi = tp + err;
        const bool belowFirst = belowFirst_[axis];
        const std::uint32_t first = belowFirst ? below : above;
        const std::uint32_t second = belowFirst ? above : below;
        // A one-sided node's payload names its missing side (node.h).
        const bool hasFirst = payload != (belowFirst ? kBelowIsEmpty : kAboveIsEmpty);
        const bool hasSecond = payload != (belowFirst ? kAboveIsEmpty : kBelowIsEmpty);
        // A missing side's mask is never read: it is used only where its side is visited.
        const Int4 visitFirst = active & (tpHi >= t0);
        const Int4 visitSecond = active & (tpLo <= t1);
        const bool anyFirst = hasFirst && anyLane(visitFirst);
        const bool anySecond = hasSecond && anyLane(visitSecond);
        if (anyFirst) {
          if (anySecond) stack[top++] = {max4(t0, tpLo), t1, visitSecond, second};
          index = first;
          t1 = min4(t1, tpHi);
          active = visitFirst;
          continue;
        }
        if (anySecond) {
          index = second;
          t0 = max4(t0, tpLo);
          active = visitSecond;
          continue;
        }
      } else if (leaf(node, index, active) && done()) {
        return;
      }
      // Pop the next cell that some ray still needs: those starting beyond a ray's closest hit
      // cannot hold a closer one for it.
      for (;;) {
        if (top == 0) return;
        const PacketEntry& e = stack[--top];
        active = e.active & ~finished_ & (e.t0 <= best_);
        if (!anyLane(active)) continue;
        index = e.node;
        t0 = e.t0;
        t1 = e.t1;
        break;
      }
    }
  }

  /// Tests the leaf's triangles for each ray that takes part, each group of four gathered once
  /// for all of them (the order of the tests does not change a ray's closest hit: hitPrecedes is
  /// a total order); whether a ray found a hit.
  bool leaf(NodeView node, std::uint32_t index, Int4 active) {
    const std::uint64_t* entries = nodes_.data() + index;
    const std::uint32_t n = node.triangleCount();
    for (std::uint32_t i = 0; i < n; ++i) __builtin_prefetch(&tris_[leafEntry(entries, i)]);
    bool found = false;
    for (std::uint32_t i = 0; i < n; i += 4) {
      const Group group = leafGroup(entries, tris_, i, n);
      const GroupVertices vertices = gatherVertices(group);
      for (int k = 0; k < 4; ++k) {
        if (!active[k] || finished_[k]) continue;
        const LaneHit lane =
            intersectWatertight4<AnyHit>(wr_[k], group, vertices, tMin_[k], best_[k], hit_[k].prim);
        if (lane.lane < 0) continue;
        hit_[k] = {lane.t, lane.u, lane.v, group.id[lane.lane]};
        best_[k] = lane.t;
        found = true;
        if constexpr (AnyHit) finished_[k] = -1;
      }
    }
    return found;
  }

  /// Whether every ray has its answer (any-hit rays: a hit each).
  bool done() const {
    if constexpr (AnyHit) return (finished_[0] & finished_[1] & finished_[2] & finished_[3]) != 0;
    return false;
  }

  const NodeArray& nodes_;
  const LeafTriangles& tris_;
  WatertightRay wr_[4];
  Float4 org_[3], rcp_[3];
  bool belowFirst_[3];
  float tMin_[4];
  Float4 best_;
  Int4 finished_ = {};
  Hit hit_[4];
};

}  // namespace

template <bool AnyHit>
void tracePacket(const NodeArray& nodes, const LeafTriangles& tris, const Aabb& bounds,
                 const RayQuery* q, Hit* out) {
  Packet<AnyHit>(nodes, tris, q).trace(bounds, q, out);
}

template void tracePacket<false>(const NodeArray&, const LeafTriangles&, const Aabb&,
                                 const RayQuery*, Hit*);
template void tracePacket<true>(const NodeArray&, const LeafTriangles&, const Aabb&,
                                const RayQuery*, Hit*);

}  // namespace kdt::detail
