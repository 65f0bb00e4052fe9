// The SAH build (Wald & Havran 2006) behind KdTree's constructor.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kdtree/kdtree.h"
#include "task_pool.h"

namespace kdt::detail {

struct BuildOutput {
  NodeArray nodes;
  LargeVector<std::uint32_t> indices;
  std::size_t peakBytes = 0;  ///< largest total of the build's tracked working memory
};

/// Builds over the triangles for which `usable` is true (the others are left out of every leaf), on
/// `threads` threads: the caller's and those of `pool` (null for one thread).
BuildOutput buildSah(const std::vector<Triangle>& triangles,
                     const std::vector<std::uint8_t>& usable, const Aabb& bounds,
                     const Config& config, TaskPool* pool, int threads);

/// The build's thread count: config.threads, or all hardware threads where it is 0.
int buildThreads(const Config& config);

/// The depth limit for n triangles: config.maxDepth, or 8 + 1.3·log2(n) as in pbrt-v3.
int depthLimit(const Config& config, std::size_t n);

}  // namespace kdt::detail
