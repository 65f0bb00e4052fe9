// The queries of many rays at once (kdtree/src/traversal_stream.cpp) answer exactly what the
// single-ray queries answer, which the other kd-tree tests hold to brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kRays = 20000;
const Aabb kUnit{{0, 0, 0}, {1, 1, 1}};

void expectOnScene(const std::vector<Triangle>& tris, std::uint32_t seed, const char* scene,
                   const Config& config = {}) {
  const KdTree tree(tris, config);
  expectStreamMatchesSingleRays(tree, generatedQueries(tris, tree.bounds(), seed, kRays),
                                std::string(scene) + ", seed " + std::to_string(seed));
}

TEST(KdTreeStream, MatchesSingleRayQueriesOnAdversarialScenes) {
  expectOnScene(randomSoup(400, kUnit, 0.1f, 1), 101, "random soup");
  std::vector<Triangle> coplanar = randomSoup(200, kUnit, 0.1f, 2);
  for (Triangle& t : coplanar) t.v0.y = t.v1.y = t.v2.y = 0.375f;
  expectOnScene(coplanar, 102, "coplanar in y = 0.375");
  std::vector<Triangle> same(200,
                             Triangle{{0.1f, 0.2f, 0.3f}, {0.9f, 0.25f, 0.4f}, {0.5f, 0.8f, 0.6f}});
  expectOnScene(same, 103, "200 identical triangles");
  std::vector<Triangle> slivers;
  for (const Triangle& t : randomSoup(300, kUnit, 0.3f, 3))
    slivers.push_back({t.v0, t.v1, t.v0 + (t.v1 - t.v0) * 0.5f + Vec3{1e-5f, 0, 1e-5f}});
  expectOnScene(slivers, 104, "slivers");
  expectOnScene({Triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, 105, "one triangle");
  expectOnScene({}, 106, "no triangle");
  expectOnScene(randomSoup(300, {{1e8f, -3e8f, 2e8f}, {3e8f, -1e8f, 4e8f}}, 0.1f, 4), 107,
                "huge coordinates");
  expectOnScene(randomSoup(300, {{-1e-8f, 2e-8f, -1e-8f}, {1e-8f, 4e-8f, 1e-8f}}, 0.1f, 5), 108,
                "tiny coordinates");
  expectOnScene(latticeCubes(4), 109, "lattice cubes");
}

TEST(KdTreeStream, MatchesSingleRayQueriesWithMollerTrumbore) {
  Config config;
  config.triangleTest = TriangleTest::MollerTrumbore;
  expectOnScene(randomSoup(300, kUnit, 0.1f, 6), 110, "random soup, Moller-Trumbore", config);
}

/// The rays that take traversal.cpp's special paths (zero and subnormal direction components,
/// non-finite values, empty or NaN intervals), among ordinary rays in one stream, so that the
/// lanes around them must carry on undisturbed. Origins on the lattice's split planes.
TEST(KdTreeStream, MatchesSingleRayQueriesOnRaysThatNeedSpecialPaths) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  std::mt19937 rng(111);
  std::uniform_int_distribution<int> cell(-1, 8), kind(0, 9);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const float specials[] = {0.0f, -0.0f, 1e-40f, -1e-40f, kInf, kNaN};
  std::vector<RayQuery> queries;
  for (int i = 0; i < kRays; ++i) {
    RayQuery q{{{float(cell(rng)), float(cell(rng)), float(cell(rng))}, {u(rng), u(rng), u(rng)}},
               0.0f,
               kInf};
    const int k = kind(rng);
    if (k < 6) q.ray.dir[i % 3] = specials[k];
    if (k == 6) q.ray.org[i % 3] = (i & 1) ? kNaN : -kInf;
    if (k == 7) q.tMin = (i & 1) ? 4.0f : kNaN;
    if (k == 7 && (i & 1)) q.tMax = 2.0f;
    if (k == 8) q.ray.dir = {0.0f, (i & 1) ? -0.0f : 0.0f, 0.0f};
    queries.push_back(q);
  }
  expectStreamMatchesSingleRays(tree, queries, "lattice cubes, special rays, seed 111");
}

/// Fewer queries than the stream has lanes, and none at all.
TEST(KdTreeStream, AnswersStreamsShorterThanItsLanes) {
  const std::vector<Triangle> tris = randomSoup(200, kUnit, 0.1f, 7);
  const KdTree tree(tris);
  const std::vector<RayQuery> all = generatedQueries(tris, tree.bounds(), 112, 20);
  for (std::size_t n = 0; n <= all.size(); ++n)
    expectStreamMatchesSingleRays(tree, {all.begin(), all.begin() + n},
                                  "random soup, first " + std::to_string(n) + " of seed 112");
}

TEST(KdTreeStream, RejectsAnswerBuffersOfAnotherSize) {
  const KdTree tree(latticeCubes(2));
  const std::vector<RayQuery> queries(3, RayQuery{{{0.5f, -3.0f, 0.5f}, {0, 1, 0}}, 0.0f, kInf});
  std::vector<Hit> hits(2);
  std::vector<std::uint8_t> occluded(4);
  EXPECT_THROW(tree.intersect(queries, hits), std::invalid_argument);
  EXPECT_THROW(tree.occluded(queries, occluded), std::invalid_argument);
}

}  // namespace
}  // namespace kdt::testing
