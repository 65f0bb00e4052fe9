// The tree stores its triangles in leaf order (kdtree/src/leaf_order.h); hits and triangles() must
// still speak of the caller's input order.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <numeric>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool same(const Triangle& a, const Triangle& b) {
  auto eq = [](Vec3 p, Vec3 q) {
    return std::bit_cast<std::uint32_t>(p.x) == std::bit_cast<std::uint32_t>(q.x) &&
           std::bit_cast<std::uint32_t>(p.y) == std::bit_cast<std::uint32_t>(q.y) &&
           std::bit_cast<std::uint32_t>(p.z) == std::bit_cast<std::uint32_t>(q.z);
  };
  return eq(a.v0, b.v0) && eq(a.v1, b.v1) && eq(a.v2, b.v2);
}

/// A 40 × 40 grid of small disjoint triangles in the plane z = 0, listed in a shuffled order (so
/// that input order and leaf order differ), with a degenerate triangle after every 97th.
std::vector<Triangle> shuffledGridWithDegenerates(std::uint32_t seed) {
  std::vector<Triangle> tris;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const float x = float(i), y = float(j);
      tris.push_back({{x, y, 0}, {x + 0.8f, y, 0}, {x, y + 0.8f, 0}});
    }
  std::mt19937 rng(seed);
  std::shuffle(tris.begin(), tris.end(), rng);
  for (std::size_t k = 97; k < tris.size(); k += 98)
    tris.insert(tris.begin() + std::ptrdiff_t(k), Triangle{{1, 1, 0}, {2, 2, 0}, {3, 3, 0}});
  return tris;
}

void expectHitsReportInputIds(TriangleTest test) {
  const std::vector<Triangle> tris = shuffledGridWithDegenerates(77);
  Config config;
  config.triangleTest = test;
  const KdTree tree(tris, config);

  // The premise: the stored order is not the input order.
  std::vector<std::uint32_t> identity(tris.size());
  std::iota(identity.begin(), identity.end(), 0u);
  ASSERT_NE(tree.triangleIds(), identity);
  std::vector<std::uint32_t> sorted = tree.triangleIds();
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(sorted, identity) << "triangleIds() is not a permutation";

  const std::vector<Triangle> back = tree.triangles();
  ASSERT_EQ(back.size(), tris.size());
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    EXPECT_TRUE(same(back[i], tris[i])) << "triangles()[" << i << "] is not input triangle " << i;
    if (isDegenerate(tris[i])) continue;
    const Vec3 c = (tris[i].v0 + tris[i].v1 + tris[i].v2) * (1.0f / 3.0f);
    const Ray ray{{c.x, c.y, 1.0f}, {0, 0, -1}};
    const Hit h = tree.intersect(ray, 0.0f, kInf);
    ASSERT_TRUE(h.valid()) << "triangle " << i << " not hit by " << str(ray, 0.0f, kInf);
    EXPECT_EQ(h.prim, i) << str(ray, 0.0f, kInf);
    EXPECT_TRUE(tree.occluded(ray, 0.0f, kInf)) << str(ray, 0.0f, kInf);
  }
}

TEST(KdTree, HitsReportInputIdsAfterLeafOrderPermutation) {
  expectHitsReportInputIds(TriangleTest::Watertight);
}

TEST(KdTree, MollerTrumboreHitsReportInputIdsAfterLeafOrderPermutation) {
  expectHitsReportInputIds(TriangleTest::MollerTrumbore);
}

TEST(KdTree, TrianglesOfALeafAreStoredTogether) {
  const std::vector<Triangle> tris = shuffledGridWithDegenerates(78);
  const KdTree tree(tris);
  // Walking the leaves in node order, each entry that is a triangle's first reference is the next
  // stored position: the stored order is the leaf order, and the degenerate ones come last.
  std::uint32_t next = 0;
  std::vector<bool> seen(tris.size());
  for (std::uint32_t entry : tree.leafIndices()) {
    ASSERT_LT(entry, tris.size());
    if (seen[entry]) continue;
    seen[entry] = true;
    EXPECT_EQ(entry, next) << "first reference to stored triangle " << entry << " out of order";
    ++next;
  }
  for (std::uint32_t p = next; p < tris.size(); ++p)
    EXPECT_TRUE(isDegenerate(tris[tree.triangleIds()[p]])) << "stored triangle " << p;
}

}  // namespace
}  // namespace kdt::testing
