// The SAH build. Nodes with more than Config::binnedAbove triangles choose their plane by min-max
// binning (Shevtsov, Soupikov & Kapustin 2007; binned_sah.cpp) over an unsorted list of clipped
// triangle bounds. Below that, the O(N log N) build of Wald & Havran (sweep_build.cpp) takes over.
// Subtrees at the top are built by parallel threads, each into its own arrays, and appended in
// depth-first order, so that the node array is the same for any thread count.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "binned_sah.h"
#include "build.h"
#include "subtree.h"
#include "sweep_build.h"

namespace kdt::detail {
namespace {

/// The traversal stack holds 64 entries; one is pushed per level at most.
constexpr int kDepthCap = 60;

void buildBinned(const BuildContext& ctx, std::vector<Ref>& refs, const Aabb& box, int depth,
                 int threads, Subtree& out) {
  SplitChoice s;
  if (refs.size() > ctx.config.binnedAbove && depth < ctx.maxDepth)
    s = findBinnedSplit(refs, box, ctx.config);
  // Where binning sees no gain, the exact sweep decides, down to whether to split at all.
  if (!s.found || s.cost > double(ctx.config.intersectionCost) * double(refs.size())) {
    sweepBuild(ctx, refs.data(), refs.size(), box, depth, threads, out);
    ctx.memory.remove(refs.capacity() * sizeof(Ref));
    std::vector<Ref>().swap(refs);
    return;
  }
  Aabb leftBox = box, rightBox = box;
  leftBox.hi[s.axis] = s.pos;
  rightBox.lo[s.axis] = s.pos;
  std::vector<Ref> left, right;
  partitionRefs(refs, ctx.tris, s, leftBox, rightBox, left, right);
  ctx.memory.add((left.capacity() + right.capacity()) * sizeof(Ref));
  ctx.memory.remove(refs.capacity() * sizeof(Ref));
  const std::size_t count = refs.size();
  std::vector<Ref>().swap(refs);

  const bool parallel = threads > 1 && count >= kParallelMinTriangles;
  const int leftThreads = parallel ? threads - threads / 2 : threads;
  const int rightThreads = parallel ? threads / 2 : threads;
  const std::size_t self = out.nodes.size();
  out.nodes.push_back(0);
  const std::uint32_t above = forkChildren(
      parallel, out,
      [&](Subtree& o) { buildBinned(ctx, left, leftBox, depth + 1, leftThreads, o); },
      [&](Subtree& o) { buildBinned(ctx, right, rightBox, depth + 1, rightThreads, o); });
  out.nodes[self] = makeInterior(s.axis, s.pos, above);
}

}  // namespace

int depthLimit(const Config& config, std::size_t n) {
  if (config.maxDepth >= 0) return std::min(config.maxDepth, kDepthCap);
  const double auto_ = 8.0 + 1.3 * std::log2(double(std::max<std::size_t>(n, 1)));
  return std::min(kDepthCap, static_cast<int>(auto_));
}

BuildOutput buildSah(const std::vector<Triangle>& triangles, const std::vector<bool>& usable,
                     const Aabb& bounds, const Config& config) {
  if (triangles.size() >= (std::size_t{1} << 30))
    throw std::length_error("kd-tree: more than 2^30 triangles");
  const int threads = config.threads > 0
                          ? config.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  MemoryTracker memory;
  std::vector<Ref> root;
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    if (usable[i]) root.push_back({triangles[i].bounds(), i});
  BuildOutput out;
  if (root.empty()) return out;
  memory.add(root.capacity() * sizeof(Ref));

  Subtree tree;
  const BuildContext ctx{triangles, config, depthLimit(config, root.size()), memory};
  buildBinned(ctx, root, bounds, 0, threads, tree);
  out.nodes = std::move(tree.nodes);
  out.indices = std::move(tree.indices);
  out.peakBytes = memory.peak() + out.nodes.capacity() * sizeof(std::uint64_t) +
                  out.indices.capacity() * sizeof(std::uint32_t);
  return out;
}

}  // namespace kdt::detail
