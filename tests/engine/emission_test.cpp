// Emission: added to the local term, seen directly and in mirrors, lighting nothing.
#include <gtest/gtest.h>

#include <random>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// A camera at (0, 3, 0) looking down at a 3x3 image of the square at y = 0.
void lookDown(Scene& scene) {
  scene.camera.position = {0.0f, 3.0f, 0.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.width = scene.camera.height = 3;
}

TEST(Emission, AddsExactlyKeToAnOtherwiseBlackSurface) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(0.0f, 4.0f);
  for (int trial = 0; trial < 20; ++trial) {
    Scene scene = test::emptyScene();
    scene.ambient = glm::vec3(0.3f);  // ka = 0: no ambient term either
    Material m = test::blackMaterial();
    m.ke = {value(rng), value(rng), value(rng)};
    test::addHorizontalSquare(scene, 0.0f, 5.0f, test::addMaterial(scene, m));
    scene.lights.push_back(test::pointLight({0.0f, 1.0f, 0.0f}, glm::vec3(1.0f)));
    lookDown(scene);
    const SceneGeometry geometry(scene, test::bruteForce());
    const glm::vec3 got = render(scene, geometry, test::exactSettings()).image.at(1, 1);
    EXPECT_EQ(got, m.ke) << "trial " << trial << ", ke (" << m.ke.x << ", " << m.ke.y << ", "
                         << m.ke.z << ")";
  }
}

TEST(Emission, TheEmissiveTextureMultipliesKeAtItsTransformedUv) {
  Scene scene = test::emptyScene();
  Texture tex;
  tex.width = 2;
  tex.height = 1;
  tex.texels = {{0.25f, 0.5f, 1.0f}, {1.0f, 0.0f, 0.5f}};
  tex.wrapS = tex.wrapT = Texture::Wrap::ClampToEdge;
  scene.textures.push_back(tex);
  Material m = test::blackMaterial();
  m.ke = glm::vec3(2.0f);
  m.emissiveTexture = 0;
  // u' = u + 0.25 (the matrix's translation column).
  m.emissiveUvTransform[2] = glm::vec3(0.25f, 0.0f, 1.0f);
  test::addHorizontalSquare(scene, 0.0f, 5.0f, test::addMaterial(scene, m));
  scene.meshes[0].uvs = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  lookDown(scene);
  // uv at the image centre is (0.5, 0.5) on this square; +0.25 in u is the right texel's centre.
  const SceneGeometry geometry(scene, test::bruteForce());
  const glm::vec3 got = render(scene, geometry, test::exactSettings()).image.at(1, 1);
  EXPECT_EQ(got, 2.0f * tex.texels[1]);
}

TEST(Emission, IsSeenInAMirrorButLightsNoOtherSurface) {
  // A mirror floor at y = 0 below an emissive ceiling facing down at y = 2; a white diffuse patch
  // beside them would be lit only by a light, and there is none.
  Scene scene = test::emptyScene();
  Material mirror = test::blackMaterial();
  mirror.kr = glm::vec3(0.5f);
  Material glow = test::blackMaterial();
  glow.ke = {0.2f, 0.4f, 0.8f};
  Material white = test::blackMaterial();
  white.kd = white.ka = glm::vec3(1.0f);
  test::addHorizontalSquare(scene, 0.0f, 0.5f, test::addMaterial(scene, mirror));
  test::addHorizontalSquare(scene, 2.0f, 50.0f, test::addMaterial(scene, glow), true);
  test::addHorizontalSquare(scene, 0.0f, 0.5f, test::addMaterial(scene, white), false,
                            {3.0f, 0.0f});
  scene.camera.position = {0.0f, 1.0f, 0.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.width = scene.camera.height = 3;
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s = test::exactSettings();
  const glm::vec3 seen = render(scene, geometry, s).image.at(1, 1);
  EXPECT_EQ(seen, 0.5f * glow.ke);  // k_r · emission of the ceiling
  scene.camera.position = {3.0f, 1.0f, 0.0f};
  scene.camera.lookAt = {3.0f, 0.0f, 0.0f};
  const glm::vec3 patch = render(scene, geometry, s).image.at(1, 1);
  EXPECT_EQ(patch, glm::vec3(0.0f));  // ambient 0, no lights: emission lights nothing
}

}  // namespace
}  // namespace kdtrace
