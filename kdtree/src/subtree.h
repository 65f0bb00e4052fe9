// What the two phases of the build (build_sah: binned upper levels; sweep_build: the exact sweep
// below) share: the output of a subtree, and the fork that builds a node's upper child as a job of
// the build's threads, into its own arrays, appended in depth-first order so that the node array
// is the same for any thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <vector>

#include "kdtree/kdtree.h"
#include "memory_tracker.h"
#include "node.h"
#include "task_pool.h"

namespace kdt::detail {

/// Below this many triangles a subtree is not worth a job of its own.
inline constexpr std::size_t kParallelMinTriangles = 4096;
/// Jobs per thread the build aims for: enough that the threads finish together where the top
/// splits are lopsided, few enough that the jobs' working memory stays small. Each job's stack is
/// fresh memory, first touched page by page (page faults cost about 10 µs each on the machines
/// measured), where one thread reuses the pages of the subtrees it has finished. On 1M triangles
/// and 2 threads (best 5 of 6 builds, two runs each): 1 job per thread 874–896 ms, 2 866–908 ms,
/// 4 944–1047 ms; 2 keeps a second job per thread for balance at no cost (docs/kdtree.md).
inline constexpr std::size_t kJobsPerThread = 2;

struct Subtree {
  NodeArray nodes;
  LargeVector<std::uint32_t> indices;
};

struct BuildContext {
  const std::vector<Triangle>& tris;
  const Config& config;
  int maxDepth;
  MemoryTracker& memory;
  int threads;
  TaskPool* pool;       ///< null for one thread
  std::size_t forkMin;  ///< a node of at least this many triangles builds its upper child as a job

  /// The pool, where a node of `count` triangles should build its upper child as a job: always
  /// at forkMin or more, and from kParallelMinTriangles up while a thread has nothing to run, so
  /// that the thread that finishes its subtrees first does not wait for the last one (lazy
  /// splitting, Tzannes, Caragea, Barua & Vishkin, PPoPP 2010). Where the jobs are cut does not
  /// change the tree (forkChildren).
  TaskPool* forkFor(std::size_t count) const {
    if (pool == nullptr || count < kParallelMinTriangles) return nullptr;
    return count >= forkMin || pool->hasIdleThread() ? pool : nullptr;
  }
};

/// Appends a subtree built on its own, moving its links and offsets behind what `out` holds.
inline void append(Subtree& out, const Subtree& part) {
  const auto nodeBase = static_cast<std::uint32_t>(out.nodes.size());
  const auto indexBase = static_cast<std::uint32_t>(out.indices.size());
  for (std::uint64_t w : part.nodes) out.nodes.push_back(relocate(w, nodeBase, indexBase));
  out.indices.insert(out.indices.end(), part.indices.begin(), part.indices.end());
}

/// Builds the children of a node, `buildRight` as a job of `pool` into its own arrays where `pool`
/// is not null; each is called with its output and returns nothing. Returns the index of the
/// upper child's node.
template <typename Left, typename Right>
std::uint32_t forkChildren(TaskPool* pool, Subtree& out, Left buildLeft, Right buildRight) {
  if (pool == nullptr) {
    buildLeft(out);
    const auto above = static_cast<std::uint32_t>(out.nodes.size());
    buildRight(out);
    if (out.nodes.size() > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
    return above;
  }
  Subtree rightTree;
  TaskPool::Job job;
  job.run = [&] { buildRight(rightTree); };
  pool->submit(job);
  try {
    buildLeft(out);
  } catch (...) {
    pool->waitFor(job);
    throw;
  }
  pool->waitFor(job);
  if (job.failure) std::rethrow_exception(job.failure);
  const auto above = static_cast<std::uint32_t>(out.nodes.size());
  append(out, rightTree);
  if (out.nodes.size() > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
  return above;
}

}  // namespace kdt::detail
