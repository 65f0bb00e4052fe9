// The kd-tree agrees with brute force on meshes: the generated ones (tests/support) on every
// clone, and the team's real meshes where ../shared/assets was found when configuring, loaded
// through the scene loader with their degenerate triangles kept (so ids are the file's order).
// Brute force costs rays × triangles, so each generated mesh gets about 10^7 triangle tests for
// random rays and as many for rays aimed at its edges and vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "../kdtree/kdtree_test_support.h"
#include "../oracle/edge_rays.h"
#include "generated_meshes.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

int raysFor(const std::vector<kdt::Triangle>& tris) {
  return int(
      std::clamp<std::size_t>(10'000'000 / std::max<std::size_t>(tris.size(), 1), 200, 10000));
}

void expectAgreement(const std::string& name, const std::vector<kdt::Triangle>& tris, int rays,
                     std::uint32_t seed) {
  ASSERT_FALSE(tris.empty()) << name;
  const kdt::KdTree tree(tris);
  const kdt::testing::Reference reference(tris);
  kdt::testing::RayGenerator gen(tris, tree.bounds(), seed);
  int failures = 0;
  for (int i = 0; i < rays && failures < 5; ++i) {
    kdt::Ray ray;
    float tMin, tMax;
    gen.next(ray, tMin, tMax);
    const std::string problem = kdt::testing::compare(tree, reference, ray, tMin, tMax);
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << name << " ray " << i << " (seed " << seed << "): " << problem;
    }
  }
}

/// Whether `org` lies on the side the triangle's winding faces, decided in double with a relative
/// margin (the oracle tests decide it exactly; here a wrong call only wastes a ray).
bool facesInDouble(const kdt::Triangle& t, kdt::Vec3 org) {
  const double a[3] = {double(t.v1.x) - t.v0.x, double(t.v1.y) - t.v0.y, double(t.v1.z) - t.v0.z};
  const double b[3] = {double(t.v2.x) - t.v0.x, double(t.v2.y) - t.v0.y, double(t.v2.z) - t.v0.z};
  const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                       a[0] * b[1] - a[1] * b[0]};
  const double d[3] = {double(org.x) - t.v0.x, double(org.y) - t.v0.y, double(org.z) - t.v0.z};
  const double s = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
  const double scale = (std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2])) *
                       (std::fabs(d[0]) + std::fabs(d[1]) + std::fabs(d[2]));
  return s > 1e-6 * scale;
}

/// Rays aimed exactly at shared edges and vertices (tests/oracle/edge_rays.h): the tree and brute
/// force agree there too.
void expectAgreementOnEdges(const std::string& name, const std::vector<kdt::Triangle>& tris,
                            int rays, std::uint32_t seed) {
  const kdt::KdTree tree(tris);
  const kdt::testing::Reference reference(tris);
  oracle::AimedRayMaker maker(tris, seed);
  int made = 0, failures = 0;
  for (int draw = 0; made < rays && draw < 50 * rays && failures < 5; ++draw) {
    const std::optional<oracle::AimedRay> aimed = maker.next(made % 2 == 1, facesInDouble);
    if (!aimed) continue;
    ++made;
    const std::string problem = kdt::testing::compare(tree, reference, aimed->ray, 0, kInfinity);
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << name << " aimed ray " << made << " (seed " << seed << "): " << problem;
    }
  }
  EXPECT_GE(made, rays / 2) << name << ": too few exact aimed rays";
}

TEST(KdTreeMeshes, MatchesBruteForceOnGeneratedMeshes) {
  std::uint32_t seed = 61;
  for (const test::IndexedMesh& mesh : test::standardMeshes()) {
    const std::vector<kdt::Triangle> tris = mesh.soup();
    expectAgreement(mesh.name, tris, raysFor(tris), seed++);
    expectAgreementOnEdges(mesh.name, tris, raysFor(tris), seed++);
  }
}

/// The queries of many rays at once give the single-ray answers, bit for bit (random rays, and a
/// camera's 320 × 240: no brute force is needed).
void expectStreamsMatch(const std::string& name, const std::vector<kdt::Triangle>& tris,
                        std::uint32_t seed, std::size_t randomQueries) {
  const kdt::KdTree tree(tris);
  kdt::testing::expectStreamMatchesSingleRays(
      tree, kdt::testing::generatedQueries(tris, tree.bounds(), seed, randomQueries),
      name + ", seed " + std::to_string(seed));
  // A camera's rays, which the streams trace as packets of four (traversal_packet.h).
  const kdt::Aabb& box = tree.bounds();
  const kdt::Vec3 centre = (box.lo + box.hi) * 0.5f, extent = box.hi - box.lo;
  kdt::testing::expectStreamMatchesSingleRays(
      tree,
      kdt::testing::cameraQueries(centre + kdt::Vec3{0.4f, 0.3f, 2.0f} * extent.z, centre, 320, 240,
                                  0.0f, kInfinity),
      name + ", camera");
}

TEST(KdTreeMeshes, StreamQueriesMatchSingleRayQueriesOnGeneratedMeshes) {
  std::uint32_t seed = 71;
  for (const test::IndexedMesh& mesh : test::standardMeshes())
    expectStreamsMatch(mesh.name, mesh.soup(), seed++, 50000);
}

#if KDTRACE_HAVE_ASSETS
std::vector<kdt::Triangle> asset(const char* relative) {
  const std::filesystem::path path = std::filesystem::path(KDTRACE_ASSETS_DIR) / relative;
  if (!std::filesystem::exists(path)) return {};
  return sceneTriangles(loadScene(path, {.keepDegenerate = true}));
}

struct AssetCase {
  const char* relative;
  int bruteForceRays;  ///< the bunny (69k triangles) gets fewer
};
const AssetCase kAssetMeshes[] = {{"meshes/stanford-bunny.obj", 1500},
                                  {"meshes/teapot.obj", 10000},
                                  {"meshes/cow.obj", 10000},
                                  {"meshes/fandisk.obj", 10000}};

TEST(KdTreeMeshes, MatchesBruteForceOnTheTeamsMeshes) {
  std::uint32_t seed = 51;
  for (const auto& [relative, rays] : kAssetMeshes) {
    const std::vector<kdt::Triangle> tris = asset(relative);
    if (tris.empty()) GTEST_SKIP() << "asset missing or empty: " << relative;
    expectAgreement(relative, tris, rays, seed++);
  }
}

TEST(KdTreeMeshes, StreamQueriesMatchSingleRayQueriesOnTheTeamsMeshes) {
  std::uint32_t seed = 55;
  for (const auto& [relative, rays] : kAssetMeshes) {
    const std::vector<kdt::Triangle> tris = asset(relative);
    if (tris.empty()) GTEST_SKIP() << "asset missing or empty: " << relative;
    expectStreamsMatch(relative, tris, seed++, 100000);
  }
}
#endif

}  // namespace
}  // namespace kdtrace
