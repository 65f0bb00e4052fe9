// The tree answers exactly what testing every triangle answers, on adversarial scenes.
#include <gtest/gtest.h>

#include <functional>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr int kRays = 100000;

void expectAgreement(const std::vector<Triangle>& tris, std::uint32_t seed,
                     TriangleTest test = TriangleTest::Watertight) {
  Config config;
  config.triangleTest = test;
  expectAgreementOnRandomRays(tris, config, seed, kRays, "");
}

const Aabb kUnit{{0, 0, 0}, {1, 1, 1}};

TEST(KdTree, MatchesBruteForceOnRandomSoup) {
  expectAgreement(randomSoup(400, kUnit, 0.1f, 1), 11);
}

TEST(KdTree, MatchesBruteForceOnLargeAndSmallTrianglesMixed) {
  std::vector<Triangle> tris = randomSoup(300, kUnit, 0.02f, 2);
  const std::vector<Triangle> big = randomSoup(30, kUnit, 0.6f, 3);
  tris.insert(tris.end(), big.begin(), big.end());
  expectAgreement(tris, 12);
}

TEST(KdTree, MatchesBruteForceWhenAllTrianglesAreCoplanar) {
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<Triangle> tris = randomSoup(200, kUnit, 0.1f, 4 + axis);
    for (Triangle& t : tris) t.v0[axis] = t.v1[axis] = t.v2[axis] = 0.375f;
    expectAgreement(tris, 13 + axis);
  }
}

TEST(KdTree, MatchesBruteForceOnManyIdenticalTriangles) {
  std::vector<Triangle> tris(200,
                             Triangle{{0.1f, 0.2f, 0.3f}, {0.9f, 0.25f, 0.4f}, {0.5f, 0.8f, 0.6f}});
  const std::vector<Triangle> soup = randomSoup(50, kUnit, 0.05f, 7);
  tris.insert(tris.end(), soup.begin(), soup.end());
  expectAgreement(tris, 16);
}

TEST(KdTree, MatchesBruteForceOnLongThinSlivers) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<Triangle> tris;
  for (int i = 0; i < 300; ++i) {
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
    const Vec3 off{u(rng) * 1e-4f, u(rng) * 1e-4f, u(rng) * 1e-4f};
    tris.push_back({a, b, a + (b - a) * 0.5f + off});
  }
  expectAgreement(tris, 17);
}

TEST(KdTree, MatchesBruteForceOnOneTriangle) {
  expectAgreement({Triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, 18);
}

TEST(KdTree, MissesEverythingWithNoTriangle) {
  expectAgreement({}, 19);
  const KdTree tree(std::vector<Triangle>{});
  EXPECT_FALSE(tree.intersect({{0, 0, 0}, {1, 0, 0}}, 0, 1e30f).valid());
  EXPECT_EQ(tree.stats().nodes, 0u);
}

TEST(KdTree, MatchesBruteForceAtHugeCoordinates) {
  const Aabb box{{1e8f, -3e8f, 2e8f}, {3e8f, -1e8f, 4e8f}};
  expectAgreement(randomSoup(300, box, 0.1f, 9), 20);
}

TEST(KdTree, MatchesBruteForceAtTinyCoordinates) {
  const Aabb box{{-1e-8f, 2e-8f, -1e-8f}, {1e-8f, 4e-8f, 1e-8f}};
  expectAgreement(randomSoup(300, box, 0.1f, 10), 21);
}

TEST(KdTree, MatchesBruteForceOnLatticeCubes) {
  expectAgreement(latticeCubes(4), 22);
}

TEST(KdTree, MatchesMollerTrumboreBruteForceWhenConfiguredSo) {
  expectAgreement(randomSoup(300, kUnit, 0.1f, 23), 24, TriangleTest::MollerTrumbore);
}

}  // namespace
}  // namespace kdt::testing
