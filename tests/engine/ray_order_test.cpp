// The wavefront integrator hands each generation to the accelerator grouped by direction octant
// (render/ray_order.h); the image stays the same only if that is a permutation that moves each
// ray's link with it.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "render/ray_order.h"

namespace kdtrace {
namespace {

TEST(RayOrder, OctantOrderIsAStablePermutationThatKeepsEachRaysLink) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  std::vector<kdt::RayQuery> queries;
  std::vector<std::uint32_t> links;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    kdt::Vec3 d{coordinate(rng), coordinate(rng), coordinate(rng)};
    if (i % 17 == 0) d.y = 0.0f;  // zero components count as negative
    queries.push_back({{{float(i), 0.0f, 0.0f}, d}, 0.0f, 1.0f});
    links.push_back(i);
  }
  std::vector<kdt::RayQuery> ordered;
  std::vector<std::uint32_t> orderedLinks;
  orderByOctant(queries, links, ordered, orderedLinks);
  ASSERT_EQ(ordered.size(), queries.size());
  ASSERT_EQ(orderedLinks.size(), queries.size());
  std::vector<int> seen(queries.size(), 0);
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    const std::uint32_t i = orderedLinks[k];
    ASSERT_LT(i, queries.size());
    ++seen[i];
    // The origin's x is the ray's input index: the link travelled with its query.
    EXPECT_EQ(ordered[k].ray.org.x, float(i)) << "position " << k;
    if (k == 0) continue;
    const unsigned before = directionOctant(ordered[k - 1].ray.dir);
    const unsigned here = directionOctant(ordered[k].ray.dir);
    EXPECT_LE(before, here) << "octants out of order at position " << k;
    if (before == here) {
      EXPECT_LT(orderedLinks[k - 1], i) << "input order lost within octant " << here << " at " << k;
    }
  }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "ray " << i;
}

}  // namespace
}  // namespace kdtrace
