// An SAH kd-tree over boxes, for the top level of instancing: its leaves hold box ids, and a query
// visits the ids of the leaves the ray passes, front to back, through a caller's function (which
// traces the ray through whatever the box stands for). Boxes are not clipped: a box that straddles
// a plane is in both children (pbrt-v3's KdTreeAccel, which builds the same way over primitive
// bounds, "Physically Based Rendering" 3rd ed. §4.4).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "kdtree/geometry.h"

namespace kdt {

/// Every tunable of the box tree's build, with its default and the reason for it.
struct BoxTreeConfig {
  /// Cost of one traversal step relative to visiting one box; only the ratio matters. A visit
  /// enters an instance (a transform and a whole bottom-level traversal), so it costs many steps:
  /// pbrt-v3 uses 1 : 80 for its primitives; 1 : 8 keeps leaves small when boxes overlap.
  float traversalCost = 1.0f;
  float visitCost = 8.0f;
  /// Bonus for a split with an empty side (pbrt-v3's emptyBonus).
  float emptyBonus = 0.5f;
  /// Maximum depth; a negative value means 8 + 1.3·log2(N), the rule of pbrt-v3.
  int maxDepth = -1;
  /// Nodes with at most this many boxes become leaves without a search for a plane.
  std::size_t maxLeafBoxes = 1;
};

class BoxTree {
 public:
  BoxTree() = default;
  /// Builds over `boxes`; the id of a box is its index in this vector. Empty boxes are in no leaf.
  /// The build sorts each node's box edges: O(N log² N), which for the ten thousands of boxes of
  /// a top level takes milliseconds.
  explicit BoxTree(std::vector<Aabb> boxes, const BoxTreeConfig& config = {});

  /// Calls visit(id, tMax) -> float for each box in each leaf the ray passes with t in
  /// [tMin, tMax], cells in front-to-back order; visit returns the new tMax (smaller after a
  /// closest hit; below tMin, e.g. -infinity, to stop at once, as an any-hit query does). After a
  /// leaf, the walk stops once tMax lies before the leaf's far end. A box in several leaves is
  /// visited once per leaf. Thread-safe.
  template <typename Visit>
  void traverse(const Ray& ray, float tMin, float tMax, Visit&& visit) const {
    using V = std::remove_reference_t<Visit>;
    walk(ray, tMin, tMax, const_cast<void*>(static_cast<const void*>(&visit)),
         [](void* f, std::uint32_t id, float t) -> float { return (*static_cast<V*>(f))(id, t); });
  }

  const Aabb& bounds() const { return bounds_; }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t leafEntryCount() const { return entries_.size(); }
  /// Bytes of the nodes and the leaf entries (the boxes are not kept after the build: a query
  /// needs only the planes).
  std::size_t bytes() const;

 private:
  /// Interior: axis 0..2, the split, the child above (the child below is the next node). Leaf:
  /// axis 3, the first entry and the count.
  struct Node {
    std::uint32_t axis : 2;
    std::uint32_t aboveOrCount : 30;
    union {
      float split;
      std::uint32_t firstEntry;
    };
  };
  using VisitFn = float (*)(void*, std::uint32_t, float);
  void walk(const Ray& ray, float tMin, float tMax, void* context, VisitFn visit) const;
  void build(const std::vector<Aabb>& boxes, std::vector<std::uint32_t>& ids, const Aabb& cell,
             int depth, const BoxTreeConfig& config, int maxDepth);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> entries_;
  Aabb bounds_;
};

}  // namespace kdt
