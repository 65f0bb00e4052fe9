// KdTree's constructor: screens out degenerate triangles, builds, and measures the tree.
#include "kdtree/kdtree.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "build.h"
#include "finish_tree.h"
#include "leaf_order.h"
#include "node.h"
#include "pack_leaves.h"

namespace kdt {
namespace {

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// The figures of Stats that come from walking the finished tree. The SAH cost is the expected
/// cost of a ray through the root box (Wald & Havran eq. 2): every node weighted by the ratio of
/// its surface area to the root's.
struct TreeWalk {
  const detail::NodeArray& nodes;
  const Config& config;
  double rootArea;
  Stats& stats;
  double depthSum = 0.0;

  /// A leaf cell: a stored leaf, or an empty one folded into its one-sided parent.
  void countLeaf(std::uint32_t triangles, int depth) {
    ++stats.leaves;
    stats.indices += triangles;
    if (triangles == 0) ++stats.emptyLeaves;
    stats.maxDepth = std::max(stats.maxDepth, depth);
    depthSum += depth;
  }

  void visit(std::uint32_t index, const Aabb& box, int depth) {
    const detail::NodeView node{nodes[index]};
    const double weight = rootArea > 0.0 ? box.surfaceArea() / rootArea : 1.0;
    ++stats.nodes;
    if (node.isLeaf()) {
      countLeaf(node.triangleCount(), depth);
      stats.sahCost += weight * config.intersectionCost * node.triangleCount();
      return;
    }
    stats.sahCost += weight * config.traversalCost;
    Aabb below = box, above = box;
    below.hi[node.axis()] = node.split();
    above.lo[node.axis()] = node.split();
    if (node.oneSided()) {
      // The folded empty leaf has no cost of its own.
      countLeaf(0, depth + 1);
      ++stats.foldedEmptyLeaves;
      visit(index + 1, node.hasBelow() ? below : above, depth + 1);
      return;
    }
    visit(index + 1, below, depth + 1);
    visit(node.aboveChild(), above, depth + 1);
  }
};

/// Which triangles the build can use (isDegenerate), and their bounds, on all build threads: one
/// piece of the input each, the pieces' boxes joined in input order, so that of equal minima (−0
/// and +0) the box keeps the first, as one pass would. A serial part of the build otherwise.
std::vector<std::uint8_t> screen(const std::vector<Triangle>& triangles, detail::TaskPool* pool,
                                 int threads, Aabb& bounds) {
  std::vector<std::uint8_t> usable(triangles.size());
  const int parts = pool != nullptr ? threads : 1;
  std::vector<Aabb> boxes(static_cast<std::size_t>(parts));
  detail::forEachPart(pool, parts, [&](std::size_t k) {
    const std::size_t end = detail::partBegin(triangles.size(), parts, k + 1);
    for (std::size_t i = detail::partBegin(triangles.size(), parts, k); i < end; ++i) {
      usable[i] = !isDegenerate(triangles[i]);
      if (usable[i]) boxes[k].extend(triangles[i].bounds());
    }
  });
  for (const Aabb& box : boxes) bounds.extend(box);
  return usable;
}

}  // namespace

bool isDegenerate(const Triangle& t) {
  if (!finite(t.v0) || !finite(t.v1) || !finite(t.v2)) return true;
  const double e1x = double(t.v1.x) - t.v0.x, e1y = double(t.v1.y) - t.v0.y,
               e1z = double(t.v1.z) - t.v0.z;
  const double e2x = double(t.v2.x) - t.v0.x, e2y = double(t.v2.y) - t.v0.y,
               e2z = double(t.v2.z) - t.v0.z;
  const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  return nx == 0.0 && ny == 0.0 && nz == 0.0;
}

KdTree::KdTree(std::vector<Triangle> triangles, const Config& config) : config_(config) {
  const auto start = std::chrono::steady_clock::now();
  const int threads = detail::buildThreads(config_);
  std::unique_ptr<detail::TaskPool> pool;
  if (threads > 1) pool = std::make_unique<detail::TaskPool>(threads);
  const std::vector<std::uint8_t> usable = screen(triangles, pool.get(), threads, bounds_);
  detail::BuildOutput built =
      detail::buildSah(triangles, usable, bounds_, config_, pool.get(), threads);
  stats_.peakBuildBytes = built.peakBytes;
  detail::FinishedTree finished = detail::finishTree(built.nodes, built.indices, triangles.size());
  built = {};
  nodes_ = std::move(finished.nodes);
  triangles_ = detail::gatherInLeafOrder(finished.ids, triangles, pool.get(), threads);
  triangles = {};
  stats_.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  stats_.triangles = triangles_.size();
  stats_.bytes =
      nodes_.size() * sizeof(std::uint64_t) + triangles_.size() * sizeof(detail::LeafTriangle);
  if (nodes_.empty()) return;
  TreeWalk walk{nodes_, config_, bounds_.surfaceArea(), stats_};
  walk.visit(0, bounds_, 0);
  stats_.meanLeafDepth = walk.depthSum / double(stats_.leaves);
  const std::size_t filled = stats_.leaves - stats_.emptyLeaves;
  stats_.meanTrianglesPerLeaf = filled ? double(stats_.indices) / double(filled) : 0.0;
}

std::vector<Triangle> KdTree::triangles() const {
  std::vector<Triangle> inInputOrder(triangles_.size());
  for (const detail::LeafTriangle& t : triangles_) inInputOrder[t.id] = t.triangle;
  return inInputOrder;
}

std::vector<std::uint32_t> KdTree::leafIndices() const {
  std::vector<std::uint32_t> entries;
  detail::forEachPackedNode(nodes_, [&](std::size_t index) {
    const detail::NodeView node{nodes_[index]};
    if (!node.isLeaf()) return;
    for (std::uint32_t i = 0; i < node.triangleCount(); ++i)
      entries.push_back(detail::leafEntry(nodes_.data() + index, i));
  });
  return entries;
}

std::vector<std::uint32_t> KdTree::triangleIds() const {
  std::vector<std::uint32_t> ids(triangles_.size());
  for (std::size_t i = 0; i < triangles_.size(); ++i) ids[i] = triangles_[i].id;
  return ids;
}

}  // namespace kdt
