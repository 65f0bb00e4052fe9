// The kd-tree agrees with brute force on real meshes, loaded through the scene loader with their
// degenerate triangles kept (so ids are the file's order). Brute force costs rays × triangles, so
// the bunny (69k triangles) gets 1.5·10^3 rays and the smaller meshes 10^4.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "../kdtree/kdtree_test_support.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace {
namespace {

void expectAgreementOnMesh(const char* relative, int rays, std::uint32_t seed) {
  const std::filesystem::path path = std::filesystem::path(KDTRACE_ASSETS_DIR) / relative;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "asset missing: " << path;
  const std::vector<kdt::Triangle> tris = sceneTriangles(loadScene(path, {.keepDegenerate = true}));
  ASSERT_FALSE(tris.empty()) << path;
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
      ADD_FAILURE() << path.filename() << " ray " << i << " (seed " << seed << "): " << problem;
    }
  }
}

TEST(KdTreeMeshes, MatchesBruteForceOnTheBunny) {
  expectAgreementOnMesh("meshes/stanford-bunny.obj", 1500, 51);
}

TEST(KdTreeMeshes, MatchesBruteForceOnTheTeapot) {
  expectAgreementOnMesh("meshes/teapot.obj", 10000, 52);
}

TEST(KdTreeMeshes, MatchesBruteForceOnTheCow) {
  expectAgreementOnMesh("meshes/cow.obj", 10000, 53);
}

TEST(KdTreeMeshes, MatchesBruteForceOnTheFandisk) {
  expectAgreementOnMesh("meshes/fandisk.obj", 10000, 54);
}

/// The queries of many rays at once give the single-ray answers, bit for bit, on the real meshes
/// (10^5 random rays each, and a camera's 320 × 240: no brute force is needed).
TEST(KdTreeMeshes, StreamQueriesMatchSingleRayQueries) {
  const char* meshes[] = {"meshes/stanford-bunny.obj", "meshes/teapot.obj", "meshes/cow.obj",
                          "meshes/fandisk.obj"};
  std::uint32_t seed = 55;
  for (const char* relative : meshes) {
    const std::filesystem::path path = std::filesystem::path(KDTRACE_ASSETS_DIR) / relative;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "asset missing: " << path;
    const std::vector<kdt::Triangle> tris =
        sceneTriangles(loadScene(path, {.keepDegenerate = true}));
    const kdt::KdTree tree(tris);
    kdt::testing::expectStreamMatchesSingleRays(
        tree, kdt::testing::generatedQueries(tris, tree.bounds(), seed, 100000),
        path.filename().string() + ", seed " + std::to_string(seed));
    ++seed;
    // A camera's rays, which the streams trace as packets of four (traversal_packet.h).
    const kdt::Aabb& box = tree.bounds();
    const kdt::Vec3 centre = (box.lo + box.hi) * 0.5f, extent = box.hi - box.lo;
    kdt::testing::expectStreamMatchesSingleRays(
        tree,
        kdt::testing::cameraQueries(centre + kdt::Vec3{0.4f, 0.3f, 2.0f} * extent.z, centre, 320,
                                    240, 0.0f, std::numeric_limits<float>::infinity()),
        path.filename().string() + ", camera");
  }
}

}  // namespace
}  // namespace kdtrace
