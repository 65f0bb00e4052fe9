// Properties of the built tree itself: determinism across thread counts, and figures that agree
// with the node array.
#include <gtest/gtest.h>

#include "../../kdtree/src/node.h"
#include "../../kdtree/src/pack_leaves.h"
#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

TEST(KdTree, TreeIsIdenticalForAnyThreadCount) {
  const std::vector<Triangle> tris = randomSoup(30000, {{0, 0, 0}, {1, 1, 1}}, 0.01f, 41);
  Config one;
  one.threads = 1;
  const KdTree reference(tris, one);
  for (int threads : {2, 3, 8}) {
    Config c;
    c.threads = threads;
    const KdTree tree(tris, c);
    EXPECT_EQ(tree.nodeWords(), reference.nodeWords()) << threads << " threads";
    EXPECT_EQ(tree.leafIndices(), reference.leafIndices()) << threads << " threads";
    EXPECT_EQ(tree.triangleIds(), reference.triangleIds()) << threads << " threads";
    EXPECT_EQ(tree.stats().sahCost, reference.stats().sahCost) << threads << " threads";
  }
}

TEST(KdTree, StatsDescribeTheNodeArray) {
  const std::vector<Triangle> tris = randomSoup(5000, {{0, 0, 0}, {1, 1, 1}}, 0.02f, 42);
  const KdTree tree(tris);
  const Stats& s = tree.stats();
  EXPECT_EQ(s.triangles, tris.size());
  EXPECT_EQ(s.nodes + s.foldedEmptyLeaves, 2 * s.leaves - 1);  // a full binary tree, once unfolded
  EXPECT_GT(s.foldedEmptyLeaves, 0u);
  EXPECT_EQ(s.indices, tree.leafIndices().size());
  EXPECT_GE(s.indices, tris.size());  // every triangle in at least one leaf
  // Each leaf's entries follow it in the node array, two to a word after the first.
  EXPECT_EQ(s.bytes, tree.nodeWords().size() * 8 + tris.size() * 40);
  EXPECT_LE(tree.nodeWords().size() * 8, s.nodes * 8 + s.indices * 4 + s.leaves * 4);
  EXPECT_LE(s.maxDepth, int(8 + 1.3 * std::log2(5000.0)));
  EXPECT_GT(s.meanLeafDepth, 5.0);
  EXPECT_GT(s.emptyLeaves, 0u);
  EXPECT_GT(s.peakBuildBytes, s.nodes * 8 + s.indices * 4);
  EXPECT_GT(s.buildSeconds, 0.0);
  // The SAH must expect an order of magnitude less work than testing everything (cost K_I·N
  // for one leaf; a single leaf would be 100%).
  EXPECT_LT(s.sahCost, 0.1 * Config{}.intersectionCost * tris.size());
  std::size_t referenced = 0, nodes = 0;
  detail::forEachPackedNode(tree.nodeWords(), [&](std::size_t index) {
    ++nodes;
    const detail::NodeView n{tree.nodeWords()[index]};
    if (!n.isLeaf()) return;
    referenced += n.triangleCount();
    // Folding leaves no empty leaf beside a sibling: a stored leaf is never empty (the root
    // aside, which has triangles here).
    EXPECT_GT(n.triangleCount(), 0u);
  });
  EXPECT_EQ(nodes, s.nodes);
  EXPECT_EQ(referenced, s.indices);
  EXPECT_NEAR(s.meanTrianglesPerLeaf, double(s.indices) / double(s.leaves - s.emptyLeaves), 1e-9);
}

TEST(KdTree, NodesAreEightBytes) {
  const KdTree tree(randomSoup(100, {{0, 0, 0}, {1, 1, 1}}, 0.1f, 43));
  EXPECT_EQ(sizeof(tree.nodeWords()[0]), 8u);
}

TEST(KdTree, MaxDepthZeroGivesOneLeafThatStillAnswers) {
  const std::vector<Triangle> tris = randomSoup(200, {{0, 0, 0}, {1, 1, 1}}, 0.1f, 44);
  Config c;
  c.maxDepth = 0;
  const KdTree tree(tris, c);
  EXPECT_EQ(tree.stats().nodes, 1u);
  const Reference reference(tris);
  RayGenerator rays(tris, tree.bounds(), 45);
  for (int i = 0; i < 2000; ++i) {
    Ray r;
    float t0, t1;
    rays.next(r, t0, t1);
    const std::string problem = compare(tree, reference, r, t0, t1);
    ASSERT_TRUE(problem.empty()) << problem;
  }
}

TEST(KdTree, IdenticalTrianglesEndInOneLeafInsteadOfDeepRecursion) {
  const std::vector<Triangle> tris(1000, Triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 1}});
  const KdTree tree(tris);
  EXPECT_LE(tree.stats().nodes, 64u);
  EXPECT_TRUE(tree.intersect({{0.2f, 0.2f, 5.0f}, {0, 0, -1}}, 0, 100).valid());
}

}  // namespace
}  // namespace kdt::testing
