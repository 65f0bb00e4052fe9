// Determinism: an image depends on the settings and the seed only, not on the thread count.
#include <gtest/gtest.h>

#include <cstring>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// A floor, a mirror-ish box, a glass box and three kinds of light: every code path of the
/// integrator runs.
Scene busyScene() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.05f);
  scene.background = {0.1f, 0.2f, 0.3f};
  Material floor = test::blackMaterial();
  floor.ka = floor.kd = {0.6f, 0.6f, 0.5f};
  floor.ks = glm::vec3(0.2f);
  floor.kr = glm::vec3(0.2f);
  Material shiny = floor;
  shiny.kd = {0.8f, 0.2f, 0.2f};
  shiny.kr = glm::vec3(0.5f);
  Material glass = test::blackMaterial();
  glass.kt = glm::vec3(0.9f);
  glass.kr = glm::vec3(0.1f);
  glass.ks = glm::vec3(0.5f);
  test::addHorizontalSquare(scene, 0.0f, 6.0f, test::addMaterial(scene, floor));
  test::addBox(scene, {-2.0f, 0.0f, -1.0f}, {-0.5f, 1.5f, 0.5f}, test::addMaterial(scene, shiny));
  test::addBox(scene, {0.2f, 0.3f, 0.0f}, {1.6f, 1.2f, 1.4f}, test::addMaterial(scene, glass));
  scene.lights.push_back(test::pointLight({2.0f, 4.0f, 3.0f}, glm::vec3(20.0f), true));
  scene.lights.push_back(test::pointLight({-3.0f, 2.0f, 1.0f}, glm::vec3(0.3f)));
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(-1.0f, -2.0f, -0.5f));
  sun.intensity = glm::vec3(0.4f);
  scene.lights.push_back(sun);
  scene.camera.position = {1.0f, 3.0f, 6.0f};
  scene.camera.lookAt = {0.0f, 0.5f, 0.0f};
  scene.camera.width = 61;  // not a multiple of the tile size
  scene.camera.height = 45;
  return scene;
}

bool bitIdentical(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

class RenderThreads : public ::testing::TestWithParam<std::pair<AaPattern, int>> {};

TEST_P(RenderThreads, OneAndTwoThreadsGiveBitIdenticalImages) {
  const Scene scene = busyScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings settings;
  settings.aa = GetParam().first;
  settings.spp = GetParam().second;
  settings.seed = 1234;
  settings.tileSize = 16;
  settings.aovs = true;
  settings.threads = 1;
  const RenderResult one = render(scene, geometry, settings);
  settings.threads = 2;
  settings.tileSize = 7;  // a different tiling too: tiles must not matter either
  const RenderResult two = render(scene, geometry, settings);
  EXPECT_TRUE(bitIdentical(one.image.rgb, two.image.rgb))
      << "aa " << int(settings.aa) << " spp " << settings.spp;
  EXPECT_EQ(one.image.depth, two.image.depth);
  EXPECT_EQ(one.image.primId, two.image.primId);
  EXPECT_EQ(one.rays.total(), two.rays.total());
  EXPECT_EQ(one.rays.shadow, two.rays.shadow);
  EXPECT_GT(one.rays.refraction, 0u);
  EXPECT_GT(one.rays.reflection, 0u);
}

INSTANTIATE_TEST_SUITE_P(Patterns, RenderThreads,
                         ::testing::Values(std::pair{AaPattern::Grid, 1},
                                           std::pair{AaPattern::Grid, 4},
                                           std::pair{AaPattern::Jitter, 4},
                                           std::pair{AaPattern::Random, 3}));

TEST(RenderSeed, DifferentSeedsChangeJitteredImagesButNotGridOnes) {
  const Scene scene = busyScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings settings;
  settings.spp = 4;
  settings.threads = 2;
  settings.aa = AaPattern::Jitter;
  const Image a = render(scene, geometry, settings).image;
  settings.seed = 99;
  const Image b = render(scene, geometry, settings).image;
  EXPECT_FALSE(bitIdentical(a.rgb, b.rgb));
  settings.aa = AaPattern::Grid;
  const Image c = render(scene, geometry, settings).image;
  settings.seed = 7;
  const Image d = render(scene, geometry, settings).image;
  EXPECT_TRUE(bitIdentical(c.rgb, d.rgb));
}

}  // namespace
}  // namespace kdtrace
