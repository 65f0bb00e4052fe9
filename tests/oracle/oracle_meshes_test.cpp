// kdtrace's closest hit against CGAL's exact answer on the team's meshes, in addition to the
// generated ones (oracle_generated_test.cpp). Built only where ../shared/assets was found when
// configuring (KDTRACE_HAVE_ASSETS, tests/CMakeLists.txt). Sizes keep the oracle_tests binary
// under a minute on the 2-core CI machine (docs/exactness.md has the measured times).
#include <gtest/gtest.h>

#include <filesystem>

#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "mesh_check.h"

#if KDTRACE_HAVE_ASSETS
namespace kdtrace::oracle {
namespace {

void checkAsset(const char* file, std::size_t random, std::size_t aimed) {
  const std::filesystem::path path = std::filesystem::path(KDTRACE_ASSETS_DIR) / "meshes" / file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "asset missing: " << path;
  checkMesh(file, sceneTriangles(loadScene(path, {.keepDegenerate = true})), random, aimed);
}

TEST(Oracle, BunnyHasNoLeaksAndHitsWithinTheErrorBound) {
  checkAsset("stanford-bunny.obj", 20000, 20000);
}
TEST(Oracle, TeapotHasNoLeaksAndHitsWithinTheErrorBound) {
  checkAsset("teapot.obj", 10000, 10000);
}
TEST(Oracle, FandiskHasNoLeaksAndHitsWithinTheErrorBound) {
  checkAsset("fandisk.obj", 10000, 10000);
}
TEST(Oracle, CowHasNoLeaksAndHitsWithinTheErrorBound) {
  checkAsset("cow.obj", 10000, 10000);
}

}  // namespace
}  // namespace kdtrace::oracle
#endif
