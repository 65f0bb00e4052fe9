// The binned upper levels of the build (Config::binnedAbove, Config::bins): exact answers on the
// adversarial scenes with binning forced down to a handful of triangles, and a SAH cost close to
// the exact sweep's.
#include <gtest/gtest.h>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr int kRays = 10000;

Config binnedDownTo(std::size_t n, int bins) {
  Config c;
  c.binnedAbove = n;
  c.bins = bins;
  return c;
}

void expectAgreement(const std::vector<Triangle>& tris, const Config& config, std::uint32_t seed) {
  expectAgreementOnRandomRays(tris, config, seed, kRays,
                              ", binnedAbove " + std::to_string(config.binnedAbove) + ", bins " +
                                  std::to_string(config.bins));
}

const Aabb kUnit{{0, 0, 0}, {1, 1, 1}};

TEST(KdTreeBinned, MatchesBruteForceWhenBinningReachesTinyNodes) {
  for (int bins : {2, 5, 32}) {
    const Config c = binnedDownTo(4, bins);
    expectAgreement(randomSoup(600, kUnit, 0.1f, 101), c, 201);
    std::vector<Triangle> mixed = randomSoup(300, kUnit, 0.02f, 102);
    const std::vector<Triangle> big = randomSoup(30, kUnit, 0.6f, 103);
    mixed.insert(mixed.end(), big.begin(), big.end());
    expectAgreement(mixed, c, 202);
  }
}

TEST(KdTreeBinned, MatchesBruteForceWhenAllTrianglesAreCoplanar) {
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<Triangle> tris = randomSoup(300, kUnit, 0.1f, 110 + axis);
    // 0.5 is a bin boundary for any even bin count: the plane the triangles lie in is a candidate.
    for (Triangle& t : tris) t.v0[axis] = t.v1[axis] = t.v2[axis] = 0.5f;
    expectAgreement(tris, binnedDownTo(4, 8), 210 + axis);
  }
}

TEST(KdTreeBinned, MatchesBruteForceOnIdenticalTriangles) {
  std::vector<Triangle> tris(300,
                             Triangle{{0.1f, 0.2f, 0.3f}, {0.9f, 0.25f, 0.4f}, {0.5f, 0.8f, 0.6f}});
  const std::vector<Triangle> soup = randomSoup(50, kUnit, 0.05f, 120);
  tris.insert(tris.end(), soup.begin(), soup.end());
  expectAgreement(tris, binnedDownTo(4, 32), 220);
}

TEST(KdTreeBinned, MatchesBruteForceWhenBinBoundariesAreLatticePlanes) {
  // latticeCubes(4) spans [0, 7] on each axis, so 7 bins put every boundary on a face plane.
  expectAgreement(latticeCubes(4), binnedDownTo(4, 7), 230);
  expectAgreement(latticeCubes(4), binnedDownTo(4, 14), 231);
}

TEST(KdTreeBinned, SahCostStaysCloseToTheExactSweep) {
  std::vector<Triangle> tris = randomSoup(20000, kUnit, 0.005f, 130);
  const std::vector<Triangle> big = randomSoup(200, kUnit, 0.1f, 131);
  tris.insert(tris.end(), big.begin(), big.end());
  Config exact;
  exact.binnedAbove = tris.size();
  const double exactCost = KdTree(tris, exact).stats().sahCost;
  for (std::size_t above : {std::size_t{1024}, std::size_t{64}}) {
    const double cost = KdTree(tris, binnedDownTo(above, 32)).stats().sahCost;
    EXPECT_LT(cost, exactCost * 1.05) << "binnedAbove " << above << ": SAH " << cost
                                      << " against the exact sweep's " << exactCost;
    // Binning chooses among fewer planes than the exact sweep, so it cannot do much better.
    EXPECT_GT(cost, exactCost * 0.95) << "binnedAbove " << above;
  }
}

TEST(KdTreeBinned, TreeIsIdenticalForAnyThreadCount) {
  const std::vector<Triangle> tris = randomSoup(20000, kUnit, 0.01f, 140);
  Config one = binnedDownTo(16, 16);
  one.threads = 1;
  const KdTree reference(tris, one);
  for (int threads : {2, 5}) {
    Config c = one;
    c.threads = threads;
    const KdTree tree(tris, c);
    EXPECT_EQ(tree.nodeWords(), reference.nodeWords()) << threads << " threads";
    EXPECT_EQ(tree.leafIndices(), reference.leafIndices()) << threads << " threads";
    EXPECT_EQ(tree.triangleIds(), reference.triangleIds()) << threads << " threads";
  }
}

}  // namespace
}  // namespace kdt::testing
