// SceneGeometry: global triangle ids and the attributes interpolated at a hit.
#include "kdtrace/scene_geometry.h"

#include <gtest/gtest.h>

#include <limits>

#include "kdtrace/error.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

void expectVec(glm::vec3 got, glm::vec3 want, const char* what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], want[c], 1e-6f)
        << what << " channel " << c << ": got (" << got.x << ", " << got.y << ", " << got.z << ")";
}

Scene twoMeshes() {
  Scene scene = test::emptyScene();
  const int second = test::addMaterial(scene, test::blackMaterial());
  test::addHorizontalSquare(scene, 0.0f, 1.0f, 0);
  Mesh m;
  m.name = "smooth";
  m.positions = {{0, 0, 5}, {2, 0, 5}, {0, 2, 5}};
  m.normals = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {0, 1}};
  m.triangles = {{0, 1, 2}};
  m.material = second;
  scene.meshes.push_back(m);
  return scene;
}

TEST(SceneGeometry, GlobalIdsMapBackToMeshAndLocalTriangle) {
  const Scene scene = twoMeshes();
  const SceneGeometry geometry(scene, test::bruteForce());
  EXPECT_EQ(geometry.triangleCount(), 3u);
  const kdt::Hit hit{1.0f, 0.25f, 0.5f, 2};
  const SurfaceHit s = geometry.surface(hit);
  EXPECT_EQ(s.mesh, 1u);
  EXPECT_EQ(s.triangle, 0u);
  EXPECT_EQ(s.material, &scene.materials[1]);
  expectVec(s.position, {0.5f, 1.0f, 5.0f}, "position");
  expectVec(s.geometricNormal, {0.0f, 0.0f, 1.0f}, "geometric normal");
  // u weights v1's normal, v weights v2's.
  expectVec(s.shadingNormal, glm::normalize(glm::vec3(0.25f, 0.5f, 0.25f)), "shading normal");
  EXPECT_NEAR(s.uv.x, 0.25f, 1e-6f);
  EXPECT_NEAR(s.uv.y, 0.5f, 1e-6f);
  // γ(7)·Σ|b_i·p_i| per component, from the barycentrics (0.25, 0.25, 0.5).
  const glm::vec3 sum = glm::vec3(0.25f * 2.0f, 0.5f * 2.0f, 5.0f);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(s.pointError[c], kdt::gammaBound(7) * sum[c]) << c;
}

TEST(SceneGeometry, ClosestHitComesThroughTheAccelerator) {
  const Scene scene = twoMeshes();
  const SceneGeometry geometry(scene, test::bruteForce());
  // From below the square, straight up: the square (y = 0) is hit, not the triangle behind it.
  const kdt::Ray ray{{0.5f, -1.0f, 0.5f}, {0.0f, 1.0f, 0.0f}};
  const kdt::Hit hit =
      geometry.accelerator().intersect(ray, 0.0f, std::numeric_limits<float>::infinity());
  ASSERT_TRUE(hit.valid());
  EXPECT_LT(hit.prim, 2u);
  EXPECT_FLOAT_EQ(hit.t, 1.0f);
  const SurfaceHit s = geometry.surface(hit);
  EXPECT_EQ(s.mesh, 0u);
  expectVec(s.shadingNormal, {0.0f, 1.0f, 0.0f}, "flat mesh uses the geometric normal");
}

// The local origin (docs/exactness.md, "Scene-local coordinates"): none for a scene around the
// world origin, so its floats are untouched; far away, a point with few significant bits within
// the scene's extent of its centre, the same for every translation by a multiple of its grid.
TEST(SceneGeometry, LocalOriginIsZeroNearTheOriginAndOnAPowerOfTwoGridFarAway) {
  Scene scene = twoMeshes();  // x, y in [-0.5, 2], z in [0, 5]: extent 5, grid 8
  EXPECT_EQ(sceneOrigin(scene), glm::vec3(0.0f));
  const glm::vec3 t(1e5f, -3e4f, 7.0f);
  for (Mesh& mesh : scene.meshes)
    for (glm::vec3& p : mesh.positions) p += t;
  const glm::vec3 o = sceneOrigin(scene);
  // z: the centre 9.5 is beyond the extent 5 from 0, and 8 is the nearest multiple of the grid.
  EXPECT_EQ(o, glm::vec3(1e5f, -3e4f, 8.0f)) << o.x << " " << o.y << " " << o.z;
  const SceneGeometry geometry(scene);
  EXPECT_EQ(geometry.origin(), o);
  // The accelerator's triangles are the local ones: the far scene's second mesh is the original
  // one moved by (0, 0, 7 - 8), exactly.
  const kdt::Triangle tri = geometry.triangle(2);
  EXPECT_EQ(tri.v0.x, 0.0f);
  EXPECT_EQ(tri.v0.z, 4.0f);
  EXPECT_EQ(SceneGeometry(scene, {}, Coordinates::World).origin(), glm::vec3(0.0f));
}

TEST(SceneGeometry, InconsistentScenesAreRefused) {
  Scene scene = twoMeshes();
  scene.meshes[1].material = 7;
  EXPECT_THROW(SceneGeometry(scene, test::bruteForce()), InputError);
  scene = twoMeshes();
  scene.meshes[1].triangles.push_back({0, 1, 3});
  EXPECT_THROW(SceneGeometry(scene, test::bruteForce()), InputError);
  scene = twoMeshes();
  scene.meshes[1].normals.pop_back();
  EXPECT_THROW(SceneGeometry(scene, test::bruteForce()), InputError);
  scene = twoMeshes();
  scene.materials[0].diffuseTexture = 0;  // no textures
  EXPECT_THROW(SceneGeometry(scene, test::bruteForce()), InputError);
}

}  // namespace
}  // namespace kdtrace
