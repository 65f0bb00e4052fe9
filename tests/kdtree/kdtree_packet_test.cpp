// Coherent rays in a stream are traced four at a time as packets (kdtree/src/traversal_packet.h),
// and still answer exactly what the single-ray queries answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kdtree_test_support.h"
#include "traversal_packet.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const Aabb kUnit{{0, 0, 0}, {1, 1, 1}};

/// How many of the runs of four queries from every fourth one on form packets in a tree of `box`.
int packets(const std::vector<RayQuery>& queries, const Aabb& box) {
  const detail::PacketCoherence coherence = detail::packetCoherence(box);
  int n = 0;
  for (std::size_t i = 0; i + 4 <= queries.size(); i += 4)
    n += detail::formsPacket(&queries[i], coherence);
  return n;
}

/// Cameras outside the scene's box, inside it, and segments ending on a plane through its centre
/// (coherent shadow rays), on a 64 × 48 grid each; the runs must mostly form packets, or the test
/// would not reach the packet traversal.
void expectCamerasOnScene(const std::vector<Triangle>& tris, const char* scene) {
  const KdTree tree(tris);
  const Aabb box = tris.empty() ? kUnit : tree.bounds();
  const Vec3 centre = (box.lo + box.hi) * 0.5f, extent = box.hi - box.lo;
  const float size = std::max(extent.x, std::max(extent.y, extent.z));
  const struct {
    Vec3 eye, target;
    float tMin, tMax;
    const char* name;
  } cameras[] = {
      {centre + Vec3{0.3f * size, 0.2f * size, 2.5f * size}, centre, 0.0f, kInf, "outside"},
      {centre + Vec3{-0.1f * size, 0.05f * size, 0.02f * size}, centre + Vec3{size, 0, 0}, 0.0f,
       kInf, "inside"},
      {box.lo + extent * 0.1f, centre, 0.01f, 1.0f, "segments"},
  };
  for (const auto& c : cameras) {
    const std::vector<RayQuery> queries = cameraQueries(c.eye, c.target, 64, 48, c.tMin, c.tMax);
    const std::string context = std::string(scene) + ", camera " + c.name;
    ASSERT_GT(packets(queries, box), 64 * 48 / 4 / 2) << context;
    expectStreamMatchesSingleRays(tree, queries, context);
  }
}

TEST(KdTreePacket, CameraRaysMatchSingleRayQueriesOnAdversarialScenes) {
  expectCamerasOnScene(randomSoup(400, kUnit, 0.1f, 201), "random soup");
  std::vector<Triangle> coplanar = randomSoup(200, kUnit, 0.1f, 202);
  for (Triangle& t : coplanar) t.v0.y = t.v1.y = t.v2.y = 0.375f;
  expectCamerasOnScene(coplanar, "coplanar in y = 0.375");
  std::vector<Triangle> same(200,
                             Triangle{{0.1f, 0.2f, 0.3f}, {0.9f, 0.25f, 0.4f}, {0.5f, 0.8f, 0.6f}});
  expectCamerasOnScene(same, "200 identical triangles");
  std::vector<Triangle> slivers;
  for (const Triangle& t : randomSoup(300, kUnit, 0.3f, 203))
    slivers.push_back({t.v0, t.v1, t.v0 + (t.v1 - t.v0) * 0.5f + Vec3{1e-5f, 0, 1e-5f}});
  expectCamerasOnScene(slivers, "slivers");
  expectCamerasOnScene({Triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, "one triangle");
  expectCamerasOnScene({}, "no triangle");
  expectCamerasOnScene(randomSoup(300, {{1e8f, -3e8f, 2e8f}, {3e8f, -1e8f, 4e8f}}, 0.1f, 204),
                       "huge coordinates");
  expectCamerasOnScene(randomSoup(300, {{-1e-8f, 2e-8f, -1e-8f}, {1e-8f, 4e-8f, 1e-8f}}, 0.1f, 205),
                       "tiny coordinates");
  expectCamerasOnScene(latticeCubes(4), "lattice cubes");
}

/// Rays whose packets are broken up (one of each four needs the single-ray path, or moves another
/// way) among packets, so that packets, lanes and single rays take turns in one stream.
TEST(KdTreePacket, BrokenPacketsAmongPacketsMatchSingleRayQueries) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  std::vector<RayQuery> queries =
      cameraQueries({-1.5f, 2.2f, -0.7f}, {4.1f, 3.9f, 4.3f}, 64, 64, 0.0f, kInf);
  for (std::size_t i = 5; i < queries.size(); i += 9) {
    if (i % 2) queries[i].ray.dir.y = 0.0f;
    if (i % 3 == 0) queries[i].ray.dir = queries[i].ray.dir * -1.0f;
  }
  ASSERT_GT(packets(queries, tree.bounds()), 64 * 64 / 4 / 2);
  expectStreamMatchesSingleRays(tree, queries, "lattice cubes, broken packets");
}

/// A stream looks for packets only where most of its first runs form them: camera rays after
/// incoherent ones (no packets looked for), and incoherent rays after camera rays (looked for in
/// vain), answer as single rays do either way.
TEST(KdTreePacket, MixedStreamsMatchSingleRayQueries) {
  const std::vector<Triangle> tris = randomSoup(500, kUnit, 0.1f, 206);
  const KdTree tree(tris);
  const std::vector<RayQuery> camera =
      cameraQueries({0.4f, 0.6f, 2.5f}, {0.5f, 0.5f, 0.5f}, 64, 48, 0.0f, kInf);
  const std::vector<RayQuery> random = generatedQueries(tris, tree.bounds(), 207, 3000);
  std::vector<RayQuery> randomFirst = random, cameraFirst = camera;
  randomFirst.insert(randomFirst.end(), camera.begin(), camera.end());
  cameraFirst.insert(cameraFirst.end(), random.begin(), random.end());
  expectStreamMatchesSingleRays(tree, randomFirst, "random soup, random rays then a camera's");
  expectStreamMatchesSingleRays(tree, cameraFirst, "random soup, a camera's rays then random ones");
}

TEST(KdTreePacket, FormsPacketsOnlyFromCloseRaysOfOneOctantOnTheCommonPath) {
  const detail::PacketCoherence unit = detail::packetCoherence(kUnit);
  const RayQuery q{{{0.5f, 0.5f, 0.5f}, {0.3f, -0.2f, 0.9f}}, 0.0f, kInf};
  std::vector<RayQuery> four(4, q);
  EXPECT_TRUE(detail::formsPacket(four.data(), unit));
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<RayQuery> other = four;
    other[3].ray.dir[axis] = -other[3].ray.dir[axis];
    EXPECT_FALSE(detail::formsPacket(other.data(), unit)) << "sign flipped on axis " << axis;
    other = four;
    other[1].ray.dir[axis] = 0.0f;
    EXPECT_FALSE(detail::formsPacket(other.data(), unit)) << "zero component on axis " << axis;
  }
  std::vector<RayQuery> empty = four;
  empty[2].tMin = 2.0f;
  empty[2].tMax = 1.0f;
  EXPECT_FALSE(detail::formsPacket(empty.data(), unit)) << "empty interval";
  std::vector<RayQuery> nan = four;
  nan[0].ray.org.x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(detail::formsPacket(nan.data(), unit)) << "NaN origin";
}

/// Rays that part early are traced faster as lanes than as a packet (traversal_packet.h): a
/// direction more than 20° from the first ray's, or an origin more than 1/16 of the box's largest
/// side from its origin, keeps four rays of one octant from forming a packet. Directions need not
/// be unit vectors.
TEST(KdTreePacket, RaysThatPartEarlyFormNoPacket) {
  const Aabb box{{0, 0, 0}, {8, 2, 4}};  // largest side 8: origins at most 0.5 apart
  const detail::PacketCoherence c = detail::packetCoherence(box);
  const RayQuery q{{{1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 1.0f}}, 0.0f, kInf};
  const auto turned = [&](float degrees, float length) {
    std::vector<RayQuery> four(4, q);
    for (RayQuery& r : four) r.ray.dir = {1e-3f, 1e-3f, 1.0f};  // one octant, off the planes
    const float a = degrees * 3.14159265f / 180.0f;
    four[2].ray.dir = Vec3{std::sin(a) + 1e-3f, 1e-3f, std::cos(a)} * length;
    return four;
  };
  for (float length : {1.0f, 1e-3f, 50.0f}) {
    EXPECT_TRUE(detail::formsPacket(turned(15.0f, length).data(), c)) << "15°, length " << length;
    EXPECT_FALSE(detail::formsPacket(turned(25.0f, length).data(), c)) << "25°, length " << length;
  }
  std::vector<RayQuery> apart = turned(0.0f, 1.0f);
  apart[3].ray.org = apart[3].ray.org + Vec3{0.3f, 0.0f, 0.3f};  // 0.42 from the first
  EXPECT_TRUE(detail::formsPacket(apart.data(), c)) << "origins 0.42 apart";
  apart[3].ray.org = apart[3].ray.org + Vec3{0.0f, 0.2f, 0.0f};  // 0.47
  EXPECT_TRUE(detail::formsPacket(apart.data(), c)) << "origins 0.47 apart";
  apart[3].ray.org = apart[3].ray.org + Vec3{0.1f, 0.0f, 0.0f};  // 0.54
  EXPECT_FALSE(detail::formsPacket(apart.data(), c)) << "origins 0.54 apart";
}

}  // namespace
}  // namespace kdt::testing
