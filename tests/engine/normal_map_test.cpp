// Normal maps: tangent frames from uvs, the perturbed shading normal, and what it leaves alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"
#include "scene/mesh_utils.h"
#include "scene/shapes.h"
#include "scene/tangents.h"

namespace kdtrace {
namespace {

/// A one-texel data texture whose texel encodes tangent-space normal `n` (glTF: c = (n + 1) / 2).
Texture normalTexel(glm::vec3 n) {
  Texture t;
  t.width = t.height = 1;
  t.texels = {0.5f * (n + 1.0f)};
  t.linear = true;
  return t;
}

/// The unit square in the z = 0 plane facing +z, uv = (x, y) (or (1 - x, y) when `mirrored`).
Mesh unitSquare(bool mirrored) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  for (const glm::vec3& p : m.positions) m.uvs.push_back({mirrored ? 1.0f - p.x : p.x, p.y});
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(Tangents, ComputedFromUvsPointAlongPlusUWithTheHandednessOfPlusV) {
  Mesh plain = unitSquare(false);
  computeTangents(plain);
  Mesh mirrored = unitSquare(true);
  computeTangents(mirrored);
  for (std::size_t i = 0; i < 4; ++i) {
    // u grows along +x: T = +x, and cross(N, T) = +y is where v grows: w = +1.
    EXPECT_NEAR(glm::distance(glm::vec3(plain.tangents[i]), glm::vec3(1, 0, 0)), 0.0f, 1e-6f) << i;
    EXPECT_EQ(plain.tangents[i].w, 1.0f) << i;
    // u grows along -x: T = -x, cross(N, T) = -y but v still grows along +y: w = -1.
    EXPECT_NEAR(glm::distance(glm::vec3(mirrored.tangents[i]), glm::vec3(-1, 0, 0)), 0.0f, 1e-6f)
        << i;
    EXPECT_EQ(mirrored.tangents[i].w, -1.0f) << i;
  }
}

TEST(Tangents, AreUnitAndPerpendicularToTheNormalOnASphere) {
  Mesh sphere = makeSphere(1.0f, 24);
  computeTangents(sphere);
  ASSERT_EQ(sphere.tangents.size(), sphere.positions.size());
  for (std::size_t i = 0; i < sphere.tangents.size(); ++i) {
    const glm::vec3 t(sphere.tangents[i]);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f) << "vertex " << i;
    EXPECT_NEAR(glm::dot(t, sphere.normals[i]), 0.0f, 1e-5f) << "vertex " << i;
  }
}

TEST(Tangents, WithoutUvsAreStillAUnitPerpendicularFrame) {
  Mesh m = unitSquare(false);
  m.uvs.clear();
  computeTangents(m);
  for (const glm::vec4& t : m.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  }
}

TEST(Tangents, AMirroringTransformFlipsTheHandednessAndMovesTheTangent) {
  Mesh m = unitSquare(false);
  computeTangents(m);
  transformMesh(m, glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1)), "test");
  for (const glm::vec4& t : m.tangents) {
    EXPECT_EQ(glm::vec3(t), glm::vec3(-1, 0, 0));
    EXPECT_EQ(t.w, -1.0f);
  }
}

/// The shading and geometric normals of a hit at (x, y) on a normal-mapped unit square (facing
/// +z, seen from +z).
struct Normals {
  glm::vec3 shading, geometric;
};
Normals hitOnMappedSquare(glm::vec3 encoded, bool mirrored, float scale, glm::vec2 at) {
  Scene scene = test::emptyScene();
  scene.textures = {normalTexel(encoded)};
  Material m = test::blackMaterial();
  m.normalTexture = 0;
  m.normalScale = scale;
  scene.materials = {m};
  scene.meshes = {unitSquare(mirrored)};
  computeTangents(scene.meshes[0]);
  const SceneGeometry geometry(scene, test::bruteForce());
  const kdt::Ray ray{{at.x, at.y, 1.0f}, {0, 0, -1}};
  const kdt::Hit hit = geometry.accelerator().intersect(ray, 0.0f, 10.0f);
  EXPECT_TRUE(hit.valid());
  const SurfaceHit s = geometry.surface(hit);
  return {s.shadingNormal, s.geometricNormal};
}

TEST(NormalMap, TiltsTheShadingNormalInTheTangentFrameAndLeavesTheGeometricNormal) {
  const float a = 0.5f;  // radians
  const glm::vec3 tiltU(std::sin(a), 0.0f, std::cos(a)), tiltV(0.0f, std::sin(a), std::cos(a));
  const float tol = 1e-5f;
  const Normals u = hitOnMappedSquare(tiltU, false, 1.0f, {0.3f, 0.6f});
  EXPECT_NEAR(glm::distance(u.shading, tiltU), 0.0f, tol);  // +x is the tangent
  const Normals v = hitOnMappedSquare(tiltV, false, 1.0f, {0.3f, 0.6f});
  EXPECT_NEAR(glm::distance(v.shading, tiltV), 0.0f, tol);  // +y the bitangent
  // Mirrored uvs: the tangent is -x, the bitangent still +y.
  const Normals mu = hitOnMappedSquare(tiltU, true, 1.0f, {0.3f, 0.6f});
  EXPECT_NEAR(glm::distance(mu.shading, glm::vec3(-tiltU.x, 0, tiltU.z)), 0.0f, tol);
  const Normals mv = hitOnMappedSquare(tiltV, true, 1.0f, {0.3f, 0.6f});
  EXPECT_NEAR(glm::distance(mv.shading, tiltV), 0.0f, tol);
  // scale multiplies X and Y before normalising (glTF normalTexture.scale).
  const Normals s = hitOnMappedSquare(tiltU, false, 0.5f, {0.3f, 0.6f});
  const glm::vec3 want = glm::normalize(glm::vec3(0.5f * tiltU.x, 0.0f, tiltU.z));
  EXPECT_NEAR(glm::distance(s.shading, want), 0.0f, tol);
  for (const Normals* h : {&u, &v, &mu, &mv, &s}) EXPECT_EQ(h->geometric, glm::vec3(0, 0, 1));
}

/// A sphere and a floor, lit by a point light and seen with reflections; `mapped` gives both a
/// normal map whose texel encodes (0, 0, 1) exactly.
Scene sphereOnFloor(bool mapped, unsigned seed) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.1f);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Material ball;
  ball.kd = {unit(rng), unit(rng), unit(rng)};
  ball.ks = glm::vec3(0.5f);
  ball.kr = glm::vec3(0.3f);
  Material floor;
  floor.kd = glm::vec3(0.6f);
  if (mapped) {
    scene.textures.push_back(normalTexel({0, 0, 1}));
    ball.normalTexture = floor.normalTexture = 0;
    ball.normalScale = 1.0f + unit(rng);
  }
  Mesh sphere = makeSphere(1.0f, 32);
  sphere.material = test::addMaterial(scene, ball);
  scene.meshes.push_back(sphere);
  test::addHorizontalSquare(scene, -1.0f, 4.0f, test::addMaterial(scene, floor));
  scene.meshes[1].normals.assign(4, glm::vec3(0, 1, 0));
  scene.meshes[1].uvs = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  for (Mesh& m : scene.meshes) computeTangents(m);
  scene.lights.push_back(test::pointLight({2.0f, 3.0f, 2.0f}, glm::vec3(1.0f)));
  scene.camera.position = {0.5f, 1.0f, 4.0f};
  scene.camera.width = 48;
  scene.camera.height = 36;
  return scene;
}

TEST(NormalMap, ATexelEncodingZZOneLeavesTheImageByteIdentical) {
  const unsigned seed = 23;
  const Scene plain = sphereOnFloor(false, seed), mapped = sphereOnFloor(true, seed);
  const SceneGeometry g0(plain), g1(mapped);
  const Image a = render(plain, g0, test::exactSettings(2)).image;
  const Image b = render(mapped, g1, test::exactSettings(2)).image;
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    if (a.rgb[i] != b.rgb[i]) {
      if (differ++ == 0) ADD_FAILURE() << "seed " << seed << ": pixel " << i << " differs";
    }
  EXPECT_EQ(differ, 0u) << "seed " << seed;
}

TEST(NormalMap, ABentNormalChangesTheShadingButNotTheSilhouette) {
  const unsigned seed = 23;
  Scene bent = sphereOnFloor(true, seed);
  bent.textures[0] = normalTexel(glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f)));
  const Scene plain = sphereOnFloor(false, seed);
  const SceneGeometry g0(plain), g1(bent);
  RenderSettings s = test::exactSettings(2);
  s.aovs = true;
  const Image a = render(plain, g0, s).image, b = render(bent, g1, s).image;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    EXPECT_EQ(a.primId[i], b.primId[i]) << "seed " << seed << ", pixel " << i;
    changed += a.rgb[i] != b.rgb[i];
  }
  EXPECT_GT(changed, a.rgb.size() / 4) << "seed " << seed;
}

}  // namespace
}  // namespace kdtrace
