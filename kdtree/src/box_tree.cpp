#include "kdtree/box_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ray_clip.h"

namespace kdt {
namespace {

/// One side of a box along an axis; at equal positions starts sort before ends, so that a box flat
/// in the plane is counted below and above the candidate there (pbrt-v3's BoundEdge order).
struct Edge {
  float position;
  std::uint32_t id;
  bool end;
  bool operator<(const Edge& o) const {
    return position < o.position || (position == o.position && !end && o.end) ||
           (position == o.position && end == o.end && id < o.id);
  }
};

std::vector<Edge> sortedEdges(const std::vector<std::uint32_t>& ids, const std::vector<Aabb>& boxes,
                              int axis) {
  std::vector<Edge> edges;
  edges.reserve(2 * ids.size());
  for (std::uint32_t id : ids) {
    edges.push_back({boxes[id].lo[axis], id, false});
    edges.push_back({boxes[id].hi[axis], id, true});
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

struct Split {
  int axis = -1;
  std::size_t edge = 0;
  float cost = std::numeric_limits<float>::infinity();
  std::vector<Edge> edges;  ///< the best axis's sorted edges, for the classification
};

/// The cheapest plane among the boxes' edges strictly inside the cell, by the surface area
/// heuristic (MacDonald & Booth 1990), sweeping each axis's sorted edges once.
Split bestSplit(const std::vector<std::uint32_t>& ids, const std::vector<Aabb>& boxes,
                const Aabb& cell, const BoxTreeConfig& config) {
  Split best;
  const Vec3 d = cell.extent();
  const float invArea = 1.0f / cell.surfaceArea();
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<Edge> edges = sortedEdges(ids, boxes, axis);
    const int o1 = (axis + 1) % 3, o2 = (axis + 2) % 3;
    std::size_t below = 0, above = ids.size();
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (edges[i].end) --above;
      const float p = edges[i].position;
      if (p > cell.lo[axis] && p < cell.hi[axis]) {
        const float areaBelow = 2 * (d[o1] * d[o2] + (p - cell.lo[axis]) * (d[o1] + d[o2]));
        const float areaAbove = 2 * (d[o1] * d[o2] + (cell.hi[axis] - p) * (d[o1] + d[o2]));
        const float bonus = (below == 0 || above == 0) ? config.emptyBonus : 0.0f;
        const float cost =
            config.traversalCost + config.visitCost * (1 - bonus) * invArea *
                                       (areaBelow * float(below) + areaAbove * float(above));
        if (cost < best.cost) {
          best.axis = axis;
          best.edge = i;
          best.cost = cost;
        }
      }
      if (!edges[i].end) ++below;
    }
    if (best.axis == axis) best.edges = std::move(edges);
  }
  return best;
}

}  // namespace

BoxTree::BoxTree(std::vector<Aabb> boxes, const BoxTreeConfig& config) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < boxes.size(); ++i)
    if (!boxes[i].empty()) {
      ids.push_back(i);
      bounds_.extend(boxes[i]);
    }
  const double n = std::max<double>(1.0, double(ids.size()));
  const int maxDepth = config.maxDepth >= 0 ? config.maxDepth : int(8 + 1.3 * std::log2(n));
  build(boxes, ids, bounds_, 0, config, std::min(maxDepth, detail::kStackSize - 4));
  nodes_.shrink_to_fit();
  entries_.shrink_to_fit();
}

void BoxTree::build(const std::vector<Aabb>& boxes, std::vector<std::uint32_t>& ids,
                    const Aabb& cell, int depth, const BoxTreeConfig& config, int maxDepth) {
  const std::size_t index = nodes_.size();
  nodes_.push_back({});
  Split split;
  if (ids.size() > config.maxLeafBoxes && depth < maxDepth && cell.surfaceArea() > 0.0f)
    split = bestSplit(ids, boxes, cell, config);
  if (split.axis < 0 || !(split.cost < config.visitCost * float(ids.size()))) {
    nodes_[index].axis = 3;
    nodes_[index].aboveOrCount = std::uint32_t(ids.size()) & ((1u << 30) - 1);
    nodes_[index].firstEntry = std::uint32_t(entries_.size());
    entries_.insert(entries_.end(), ids.begin(), ids.end());
    return;
  }
  // Below: the boxes whose start precedes the plane's edge; above: those whose end follows it.
  const std::vector<Edge>& edges = split.edges;
  std::vector<std::uint32_t> below, above;
  for (std::size_t i = 0; i < split.edge; ++i)
    if (!edges[i].end) below.push_back(edges[i].id);
  for (std::size_t i = split.edge + 1; i < edges.size(); ++i)
    if (edges[i].end) above.push_back(edges[i].id);
  std::vector<std::uint32_t>().swap(ids);
  const float plane = edges[split.edge].position;
  Aabb cellBelow = cell, cellAbove = cell;
  cellBelow.hi[split.axis] = plane;
  cellAbove.lo[split.axis] = plane;
  build(boxes, below, cellBelow, depth + 1, config, maxDepth);
  nodes_[index].axis = std::uint32_t(split.axis);
  nodes_[index].aboveOrCount = std::uint32_t(nodes_.size());
  nodes_[index].split = plane;
  build(boxes, above, cellAbove, depth + 1, config, maxDepth);
}

std::size_t BoxTree::bytes() const {
  return nodes_.size() * sizeof(Node) + entries_.size() * sizeof(std::uint32_t);
}

void BoxTree::walk(const Ray& ray, float tMin, float tMax, void* context, VisitFn visit) const {
  if (nodes_.empty() || !detail::finite(ray.org) || !detail::finite(ray.dir) || !(tMin <= tMax))
    return;
  const float org[3] = {ray.org.x, ray.org.y, ray.org.z};
  const float dir[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  const float rcp[3] = {1.0f / dir[0], 1.0f / dir[1], 1.0f / dir[2]};
  float t0 = tMin, t1 = tMax;
  if (!detail::clipToBox(org, dir, rcp, bounds_, t0, t1)) return;
  struct Entry {
    std::uint32_t node;
    float t0, t1;
  };
  Entry stack[detail::kStackSize];
  int top = 0;
  std::uint32_t node = 0;
  for (;;) {
    const Node& n = nodes_[node];
    if (n.axis != 3) {
      const int a = int(n.axis);
      // Widened like the kd-tree's plane distances (ray_clip.h), so that no rounding culls a cell.
      const float tp =
          dir[a] == 0.0f ? std::numeric_limits<float>::infinity() : (n.split - org[a]) * rcp[a];
      const float tLo = tp - std::fabs(tp) * detail::kWiden;
      const float tHi = tp + std::fabs(tp) * detail::kWiden;
      const bool belowFirst = org[a] < n.split || (org[a] == n.split && dir[a] <= 0.0f);
      const std::uint32_t first = belowFirst ? node + 1 : n.aboveOrCount;
      const std::uint32_t second = belowFirst ? n.aboveOrCount : node + 1;
      if (tLo > t1 || tHi <= 0.0f) {
        node = first;
      } else if (tHi < t0) {
        node = second;
      } else {
        stack[top++] = {second, std::max(t0, tLo), t1};
        node = first;
        t1 = std::min(t1, tHi);
      }
      continue;
    }
    for (std::uint32_t i = 0; i < n.aboveOrCount; ++i) {
      tMax = visit(context, entries_[n.firstEntry + i], tMax);
      if (tMax < tMin) return;
    }
    // Cells further on start at or after t1: none can hold a hit before tMax.
    if (tMax <= t1) return;
    do {
      if (top == 0) return;
      --top;
      node = stack[top].node;
      t0 = stack[top].t0;
      t1 = std::min(stack[top].t1, tMax);
    } while (t0 > t1);
  }
}

}  // namespace kdt
