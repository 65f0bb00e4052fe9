// Secondary rays must not re-hit their own surface at any scene scale: the origin offset follows
// each hit's own rounding error (render/ray_offset.h), so the same scene at 1e-3, 1 and 1e4 gives
// the same picture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "kdtrace/image_io.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// A reflective floor, a Phong box standing on it (contact shadow), a glass box floating above
/// it, a point light at a grazing angle with inverse-square falloff and a directional light.
Scene scaledScene(float s) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.08f);
  scene.background = {0.2f, 0.3f, 0.4f};
  Material floor = test::blackMaterial();
  floor.ka = floor.kd = {0.7f, 0.7f, 0.6f};
  floor.ks = glm::vec3(0.3f);
  floor.kr = glm::vec3(0.25f);
  Material box = floor;
  box.kd = {0.7f, 0.3f, 0.2f};
  box.kr = glm::vec3(0.0f);
  Material glass = test::blackMaterial();
  glass.kt = glm::vec3(0.85f);
  glass.kr = glm::vec3(0.1f);
  test::addHorizontalSquare(scene, 0.0f, 4.0f * s, test::addMaterial(scene, floor));
  test::addBox(scene, glm::vec3(-1.2f, 0.0f, -0.5f) * s, glm::vec3(-0.2f, 1.0f, 0.5f) * s,
               test::addMaterial(scene, box));
  test::addBox(scene, glm::vec3(0.3f, 0.4f, -0.2f) * s, glm::vec3(1.3f, 1.1f, 0.8f) * s,
               test::addMaterial(scene, glass));
  // Inverse-square intensity scales with s² so that the irradiance stays the same.
  scene.lights.push_back(
      test::pointLight(glm::vec3(3.5f, 0.6f, 2.0f) * s, glm::vec3(4.0f) * s * s, true));
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(-1.0f, -0.15f, -0.3f));  // grazing: acne-prone
  sun.intensity = glm::vec3(0.5f);
  scene.lights.push_back(sun);
  scene.camera.position = glm::vec3(0.5f, 2.0f, 5.0f) * s;
  scene.camera.lookAt = glm::vec3(0.0f, 0.4f, 0.0f) * s;
  scene.camera.width = 96;
  scene.camera.height = 64;
  return scene;
}

std::vector<std::uint8_t> render8(float scale, const AcceleratorOptions& accelerator) {
  const Scene scene = scaledScene(scale);
  const SceneGeometry geometry(scene, accelerator);
  RenderSettings settings;
  settings.spp = 1;
  settings.maxDepth = 4;
  settings.threads = 2;
  const Image image = render(scene, geometry, settings).image;
  std::vector<std::uint8_t> bytes;
  for (const glm::vec3& c : image.rgb)
    for (int k = 0; k < 3; ++k) bytes.push_back(linearToSrgb8(c[k]));
  return bytes;
}

/// Scaling by a power of ten is not exact in binary floating point, so a value that sits on an
/// 8-bit rounding boundary may flip by one level; acne or leaking light changes pixels by tens of
/// levels.
void expectSameImage(const std::vector<std::uint8_t>& reference,
                     const std::vector<std::uint8_t>& scaled, const std::string& label) {
  ASSERT_EQ(scaled.size(), reference.size());
  int differing = 0, worst = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const int diff = std::abs(int(scaled[i]) - int(reference[i]));
    differing += diff != 0;
    worst = std::max(worst, diff);
  }
  EXPECT_LE(worst, 1) << label;
  EXPECT_LE(differing, int(reference.size() / 200)) << label;
}

TEST(RenderScale, SameSceneAtScales1eMinus3And1And1e4GivesTheSame8BitImage) {
  const std::vector<std::uint8_t> reference = render8(1.0f, test::bruteForce());
  for (const float scale : {1e-3f, 1e4f})
    expectSameImage(reference, render8(scale, test::bruteForce()),
                    "scale " + std::to_string(scale));
}

/// The renderer's default accelerator, the kd-tree, with either triangle test: its secondary
/// rays start on split planes and at triangle edges, where a traversal or a non-watertight test
/// could lose or re-find the surface they leave.
TEST(RenderScale, KdTreeRendersTheSameImageAsBruteForceAtEveryScale) {
  const std::vector<std::uint8_t> reference = render8(1.0f, test::bruteForce());
  for (const kdt::TriangleTest testKind :
       {kdt::TriangleTest::Watertight, kdt::TriangleTest::MollerTrumbore})
    for (const float scale : {1e-3f, 1.0f, 1e4f}) {
      AcceleratorOptions options;
      options.triangleTest = testKind;
      expectSameImage(
          reference, render8(scale, options),
          "kd-tree, test " + std::to_string(int(testKind)) + ", scale " + std::to_string(scale));
    }
}

}  // namespace
}  // namespace kdtrace
