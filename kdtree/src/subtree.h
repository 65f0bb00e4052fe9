// What the two phases of the build (binned_build: binned upper levels; sweep_build: the exact
// sweep below) share: the output of a subtree, and the fork that builds a node's children on two
// threads, each into its own arrays, appended in depth-first order so that the node array is the
// same for any thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include "kdtree/kdtree.h"
#include "memory_tracker.h"
#include "node.h"

namespace kdt::detail {

/// Below this many triangles a subtree is not worth a thread of its own.
inline constexpr std::size_t kParallelMinTriangles = 4096;

struct Subtree {
  std::vector<std::uint64_t> nodes;
  std::vector<std::uint32_t> indices;
};

struct BuildContext {
  const std::vector<Triangle>& tris;
  const Config& config;
  int maxDepth;
  MemoryTracker& memory;
};

/// Appends a subtree built on its own, moving its links and offsets behind what `out` holds.
inline void append(Subtree& out, const Subtree& part) {
  const auto nodeBase = static_cast<std::uint32_t>(out.nodes.size());
  const auto indexBase = static_cast<std::uint32_t>(out.indices.size());
  for (std::uint64_t w : part.nodes) out.nodes.push_back(relocate(w, nodeBase, indexBase));
  out.indices.insert(out.indices.end(), part.indices.begin(), part.indices.end());
}

/// Builds the children of a node, `buildRight` on a thread of its own into its own arrays when
/// `parallel`; each is called with its output and returns nothing. Returns the index of the upper
/// child's node.
template <typename Left, typename Right>
std::uint32_t forkChildren(bool parallel, Subtree& out, Left buildLeft, Right buildRight) {
  if (!parallel) {
    buildLeft(out);
    const auto above = static_cast<std::uint32_t>(out.nodes.size());
    buildRight(out);
    if (out.nodes.size() > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
    return above;
  }
  Subtree rightTree;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      buildRight(rightTree);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  try {
    buildLeft(out);
  } catch (...) {
    worker.join();
    throw;
  }
  worker.join();
  if (failure) std::rethrow_exception(failure);
  const auto above = static_cast<std::uint32_t>(out.nodes.size());
  append(out, rightTree);
  if (out.nodes.size() > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
  return above;
}

}  // namespace kdt::detail
