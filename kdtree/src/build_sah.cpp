// The SAH build. Nodes with more than Config::binnedAbove triangles choose their plane by min-max
// binning (Shevtsov, Soupikov & Kapustin 2007; binned_sah.cpp) over an unsorted list of clipped
// triangle bounds (the root over the triangles themselves, root_split.h). Below that, the O(N log
// N) build of Wald & Havran (sweep_build.cpp) takes over. Subtrees at the top are built as jobs of
// a pool of threads (task_pool.h), each into its own arrays, and appended in depth-first order, so
// that the node array is the same for any thread count.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>

#include "binned_sah.h"
#include "build.h"
#include "root_split.h"
#include "scratch_stack.h"
#include "subtree.h"
#include "sweep_build.h"

namespace kdt::detail {
namespace {

/// The traversal stack holds 64 entries; one is pushed per level at most.
constexpr int kDepthCap = 60;
/// The stack of refs a build reserves, per ref at its root: the root's refs, the room pushed for
/// the right child of each node on the path (about half of the node's), and the straddlers'
/// copies (about a quarter more on the 1M bunnies) fit in 3 with room to spare.
constexpr std::size_t kRoomPerRef = 3;

/// One job's refs of the binned nodes on the current path: a split writes its left child's refs
/// over its own and pushes its right child's (fresh memory per node cost page faults and copies
/// as the vectors grew).
using RefStack = ScratchStack<Ref>;

void buildBinned(const BuildContext& ctx, RefStack& stack, std::size_t begin, std::size_t n,
                 const Aabb& box, int depth, Subtree& out);

/// Whether a binned split is worth making; where it is not, the exact sweep decides, down to
/// whether to split at all.
bool worthSplitting(const BuildContext& ctx, const SplitChoice& s, std::size_t n) {
  return s.found && s.cost <= double(ctx.config.intersectionCost) * double(n);
}

/// Makes the split `s` of a node of `n` triangles in `box`, whose left child's refs
/// `partition(right)` writes at `leftBegin` in `stack` and its right child's at `right` (room for
/// `n`), returning the two counts; then builds both children.
template <typename Partition>
void splitNode(const BuildContext& ctx, RefStack& stack, std::size_t leftBegin, std::size_t n,
               const Aabb& box, const SplitChoice& s, int depth, Subtree& out,
               Partition partition) {
  Aabb leftBox = box, rightBox = box;
  leftBox.hi[s.axis] = s.pos;
  rightBox.lo[s.axis] = s.pos;
  // The upper child of a node built as a job gets a stack of its own, and the partition writes its
  // refs there: copying them there before queueing the job kept the other threads waiting (on 1M
  // triangles, 36 ms at the root).
  TaskPool* pool = ctx.forkFor(n);
  std::optional<RefStack> own;
  if (pool != nullptr) own.emplace(kRoomPerRef * n, ctx.memory);
  RefStack& rightStack = own ? *own : stack;
  const std::size_t mark = stack.top;
  const std::size_t rightBegin = rightStack.push(n);
  // Plain variables, not a structured binding: Clang 14 (Debian 12's, used by the fuzz build)
  // cannot capture bindings in the lambdas below.
  const auto counts = partition(rightStack.at(rightBegin));
  const std::size_t nl = counts.first, nr = counts.second;
  rightStack.top = rightBegin + nr;

  const std::size_t self = out.nodes.size();
  out.nodes.push_back(0);
  const std::uint32_t above = forkChildren(
      pool, out, [&](Subtree& o) { buildBinned(ctx, stack, leftBegin, nl, leftBox, depth + 1, o); },
      [&](Subtree& o) { buildBinned(ctx, rightStack, rightBegin, nr, rightBox, depth + 1, o); });
  out.nodes[self] = makeInterior(s.axis, s.pos, above);
  stack.top = mark;
}

/// Builds the subtree of the `n` refs at `begin` in `stack`, whose box is `box`.
void buildBinned(const BuildContext& ctx, RefStack& stack, std::size_t begin, std::size_t n,
                 const Aabb& box, int depth, Subtree& out) {
  SplitChoice s;
  if (n > ctx.config.binnedAbove && depth < ctx.maxDepth)
    s = findBinnedSplit(stack.at(begin), n, box, ctx.config);
  if (!worthSplitting(ctx, s, n)) {
    sweepBuild(ctx, stack.at(begin), n, box, depth, out);
    return;
  }
  // The left child's refs overwrite the node's (partitionRefs).
  splitNode(ctx, stack, begin, n, box, s, depth, out,
            [&](Ref* right) { return partitionRefs(stack.at(begin), n, ctx.tris, s, box, right); });
}

/// Builds the whole tree of the `n` usable triangles, whose box is `box`: the root straight from
/// the triangles (root_split.h).
void buildRoot(const BuildContext& ctx, const RootInput& in, RefStack& stack, std::size_t n,
               const Aabb& box, Subtree& out) {
  SplitChoice s;
  if (n > ctx.config.binnedAbove && ctx.maxDepth > 0) s = findRootSplit(in, n, box, ctx.config);
  const std::size_t begin = stack.push(n);
  if (!worthSplitting(ctx, s, n)) {
    writeRootRefs(in, stack.at(begin));
    sweepBuild(ctx, stack.at(begin), n, box, 0, out);
    return;
  }
  splitNode(ctx, stack, begin, n, box, s, 0, out,
            [&](Ref* right) { return partitionRoot(in, s, box, stack.at(begin), right); });
}

}  // namespace

int depthLimit(const Config& config, std::size_t n) {
  if (config.maxDepth >= 0) return std::min(config.maxDepth, kDepthCap);
  const double auto_ = 8.0 + 1.3 * std::log2(double(std::max<std::size_t>(n, 1)));
  return std::min(kDepthCap, static_cast<int>(auto_));
}

int buildThreads(const Config& config) {
  return config.threads > 0 ? config.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

BuildOutput buildSah(const std::vector<Triangle>& triangles,
                     const std::vector<std::uint8_t>& usable, const Aabb& bounds,
                     const Config& config, TaskPool* pool, int threads) {
  if (triangles.size() >= (std::size_t{1} << 30))
    throw std::length_error("kd-tree: more than 2^30 triangles");
  MemoryTracker memory;
  std::size_t n = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) n += usable[i];
  BuildOutput out;
  if (n == 0) return out;
  RefStack stack(kRoomPerRef * n, memory);

  Subtree tree;
  // Room for what the 1M bunnies need at K_T : K_I = 3 : 1 (1.44 nodes and 2.47 entries per
  // triangle, the default; 0.62 and 2.01 at 6 : 1): growing the arrays by doubling cost copies and
  // page faults of up to twice their size, and room never written costs no page.
  tree.nodes.reserve(n + n / 2);
  tree.indices.reserve(2 * n + n / 2);
  const std::size_t forkMin = std::max(kParallelMinTriangles, n / (kJobsPerThread * threads));
  const BuildContext ctx{triangles, config, depthLimit(config, n), memory, threads, pool, forkMin};
  buildRoot(ctx, {triangles, usable, pool, pool != nullptr ? threads : 1}, stack, n, bounds, tree);
  out.nodes = std::move(tree.nodes);
  out.indices = std::move(tree.indices);
  out.peakBytes = memory.peak() + out.nodes.capacity() * sizeof(std::uint64_t) +
                  out.indices.capacity() * sizeof(std::uint32_t);
  return out;
}

}  // namespace kdt::detail
