// First version: one leaf holding every usable triangle (the SAH sweep replaces it).
#include <cmath>

#include "build.h"
#include "node.h"

namespace kdt::detail {

int depthLimit(const Config& config, std::size_t n) {
  if (config.maxDepth >= 0) return std::min(config.maxDepth, 60);
  return std::min(60, static_cast<int>(8 + 1.3 * std::log2(double(std::max<std::size_t>(n, 1)))));
}

BuildOutput buildSah(const std::vector<Triangle>& triangles, const std::vector<bool>& usable,
                     const Aabb&, const Config&) {
  BuildOutput out;
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    if (usable[i]) out.indices.push_back(i);
  if (out.indices.empty()) return out;
  out.nodes.push_back(makeLeaf(static_cast<std::uint32_t>(out.indices.size()), 0));
  return out;
}

}  // namespace kdt::detail
