// The SAH build. Nodes with more than Config::binnedAbove triangles choose their plane by min-max
// binning (Shevtsov, Soupikov & Kapustin 2007; binned_sah.cpp) over an unsorted list of clipped
// triangle bounds. Below that, the O(N log N) build of Wald & Havran (sweep_build.cpp) takes over.
// Subtrees at the top are built as jobs of a pool of threads (task_pool.h), each into its own
// arrays, and appended in depth-first order, so that the node array is the same for any thread
// count.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>

#include "binned_sah.h"
#include "build.h"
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

/// Builds the subtree of the `n` refs at `begin` in `stack`, whose box is `box`.
void buildBinned(const BuildContext& ctx, RefStack& stack, std::size_t begin, std::size_t n,
                 const Aabb& box, int depth, Subtree& out) {
  SplitChoice s;
  if (n > ctx.config.binnedAbove && depth < ctx.maxDepth)
    s = findBinnedSplit(stack.at(begin), n, box, ctx.config);
  // Where binning sees no gain, the exact sweep decides, down to whether to split at all.
  if (!s.found || s.cost > double(ctx.config.intersectionCost) * double(n)) {
    sweepBuild(ctx, stack.at(begin), n, box, depth, out);
    return;
  }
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
  const auto counts =
      partitionRefs(stack.at(begin), n, ctx.tris, s, leftBox, rightBox, rightStack.at(rightBegin));
  const std::size_t nl = counts.first, nr = counts.second;
  rightStack.top = rightBegin + nr;

  const std::size_t self = out.nodes.size();
  out.nodes.push_back(0);
  const std::uint32_t above = forkChildren(
      pool, out, [&](Subtree& o) { buildBinned(ctx, stack, begin, nl, leftBox, depth + 1, o); },
      [&](Subtree& o) { buildBinned(ctx, rightStack, rightBegin, nr, rightBox, depth + 1, o); });
  out.nodes[self] = makeInterior(s.axis, s.pos, above);
  stack.top = mark;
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

BuildOutput buildSah(const std::vector<Triangle>& triangles, const std::vector<bool>& usable,
                     const Aabb& bounds, const Config& config, TaskPool* pool, int threads) {
  if (triangles.size() >= (std::size_t{1} << 30))
    throw std::length_error("kd-tree: more than 2^30 triangles");
  MemoryTracker memory;
  // Each thread writes the root refs of one piece of the input, behind those of the pieces before
  // (first touching a fresh 29 MB array, mostly page faults, took 81 ms on one thread).
  const int parts = pool != nullptr ? threads : 1;
  const auto pieceBegin = [&](int k) { return triangles.size() * std::size_t(k) / parts; };
  std::vector<std::size_t> firstRef(std::size_t(parts) + 1, 0);
  for (int k = 0; k < parts; ++k) {
    firstRef[k + 1] = firstRef[k];
    for (std::size_t i = pieceBegin(k); i < pieceBegin(k + 1); ++i) firstRef[k + 1] += usable[i];
  }
  const std::size_t n = firstRef[parts];
  BuildOutput out;
  if (n == 0) return out;
  RefStack stack(kRoomPerRef * n, memory);
  Ref* root = stack.at(stack.push(n));
  parallelFor(pool, parts, std::size_t(parts), [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) {
      std::size_t j = firstRef[k];
      for (std::size_t i = pieceBegin(int(k)); i < pieceBegin(int(k) + 1); ++i)
        if (usable[i]) root[j++] = {triangles[i].bounds(), static_cast<std::uint32_t>(i)};
    }
  });

  Subtree tree;
  // Room for about what the 1M bunnies need (1.44 nodes and 2.47 entries per triangle): growing
  // the arrays by doubling cost copies and page faults of up to twice their size.
  tree.nodes.reserve(n + n / 2);
  tree.indices.reserve(2 * n + n / 2);
  const std::size_t forkMin = std::max(kParallelMinTriangles, n / (kJobsPerThread * threads));
  const BuildContext ctx{triangles, config, depthLimit(config, n), memory, threads, pool, forkMin};
  buildBinned(ctx, stack, 0, n, bounds, 0, tree);
  out.nodes = std::move(tree.nodes);
  out.indices = std::move(tree.indices);
  out.peakBytes = memory.peak() + out.nodes.capacity() * sizeof(std::uint64_t) +
                  out.indices.capacity() * sizeof(std::uint32_t);
  return out;
}

}  // namespace kdt::detail
