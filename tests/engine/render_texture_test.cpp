// Bilinear lookup with wrap modes, and the diffuse texture in the shading sum.
#include <gtest/gtest.h>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"
#include "shading/texture_sampling.h"

namespace kdtrace {
namespace {

Texture twoByTwo(Texture::Wrap wrap) {
  Texture t;
  t.width = t.height = 2;
  // Row 0 is the top (v = 1).
  t.texels = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  t.wrapS = t.wrapT = wrap;
  return t;
}

TEST(TextureSampling, WrapModesFollowOpenGL) {
  using W = Texture::Wrap;
  const int repeat[] = {2, 3, 0, 1, 2, 3, 0};  // i = -2..4, size 4
  const int clamp[] = {0, 0, 0, 1, 2, 3, 3};
  const int mirror[] = {1, 0, 0, 1, 2, 3, 3};
  for (int i = -2; i <= 4; ++i) {
    EXPECT_EQ(wrapTexel(i, 4, W::Repeat), repeat[i + 2]) << i;
    EXPECT_EQ(wrapTexel(i, 4, W::ClampToEdge), clamp[i + 2]) << i;
    EXPECT_EQ(wrapTexel(i, 4, W::MirroredRepeat), mirror[i + 2]) << i;
  }
  EXPECT_EQ(wrapTexel(5, 4, W::MirroredRepeat), 2);
  EXPECT_EQ(wrapTexel(8, 4, W::MirroredRepeat), 0);
}

TEST(TextureSampling, TexelCentresAreExactAndMidpointsAverage) {
  const Texture t = twoByTwo(Texture::Wrap::ClampToEdge);
  EXPECT_EQ(sampleBilinear(t, {0.25f, 0.75f}), glm::vec3(1, 0, 0));  // top-left texel
  EXPECT_EQ(sampleBilinear(t, {0.75f, 0.75f}), glm::vec3(0, 1, 0));
  EXPECT_EQ(sampleBilinear(t, {0.25f, 0.25f}), glm::vec3(0, 0, 1));
  EXPECT_EQ(sampleBilinear(t, {0.5f, 0.5f}), glm::vec3(0.5f, 0.5f, 0.5f));
  EXPECT_EQ(sampleBilinear(t, {0.0f, 0.75f}), glm::vec3(1, 0, 0));  // clamped at the edge
  const Texture r = twoByTwo(Texture::Wrap::Repeat);
  EXPECT_EQ(sampleBilinear(r, {0.0f, 0.75f}), glm::vec3(0.5f, 0.5f, 0.0f));  // wraps to texel 1
  EXPECT_EQ(sampleBilinear(r, {3.25f, -1.75f}), glm::vec3(0, 0, 1));
}

TEST(TextureSampling, DiffuseTextureMultipliesKdAndKa) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.2f);
  Texture tex;
  tex.width = tex.height = 1;
  tex.texels = {{0.5f, 0.25f, 1.0f}};
  scene.textures.push_back(tex);
  Material m = test::blackMaterial();
  m.ka = glm::vec3(1.0f);
  m.kd = glm::vec3(0.8f);
  m.diffuseTexture = 0;
  test::addHorizontalSquare(scene, 0.0f, 5.0f, test::addMaterial(scene, m));
  scene.meshes[0].uvs = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  scene.lights.push_back(test::pointLight({0.0f, 1.0f, 0.0f}, glm::vec3(1.0f)));
  scene.camera.position = {0.0f, 3.0f, 0.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.width = scene.camera.height = 3;
  const SceneGeometry geometry(scene, test::bruteForce());
  const glm::vec3 got = render(scene, geometry, test::exactSettings()).image.at(1, 1);
  const glm::vec3 want = tex.texels[0] * (0.2f + 0.8f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-6f) << "channel " << c;
}

}  // namespace
}  // namespace kdtrace
