// Moving a scene away from the origin must not change its picture beyond what the rounding of its
// vertices explains: secondary-ray offsets come from each hit's own error bound
// (engine/src/render/ray_offset.h, docs/exactness.md "Secondary-ray offsets from the hit's error
// bound"), so far from the origin they stay a few ulps of the coordinates and skip no blocker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// Coordinates on a 1/128 grid, where floats at 10⁵ (ulp 1/128) still are exact: the translated
/// scene is then exactly the same scene, and what differs comes from the arithmetic on it (the
/// offsets included), not from rounding the input. Off the grid, vertex and camera rounding alone
/// change a few hundred pixels at 10⁵ (docs/exactness.md).
glm::vec3 onGrid(glm::vec3 v) {
  return glm::round(v * 128.0f) / 128.0f;
}

/// A reflective floor, a Phong box standing on it (contact shadow), a vertical mirror behind it, a
/// glass box, a point light with inverse-square falloff and a low directional light: shadows,
/// reflections and refraction, each of which a too-large offset breaks.
/// The scene's point v, on the grid, scaled by `j` (off the grid unless 1, so that the translation
/// rounds each vertex by its own amount) and then translated by `t`.
glm::vec3 place(glm::vec3 t, glm::vec3 j, glm::vec3 v) {
  return t + onGrid(v) * j;
}

Scene translatedScene(glm::vec3 t, glm::vec3 j) {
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
  Material mirror = test::blackMaterial();
  mirror.kd = glm::vec3(0.05f);
  mirror.kr = glm::vec3(0.9f);
  Material glass = test::blackMaterial();
  glass.kt = glm::vec3(0.85f);
  glass.kr = glm::vec3(0.1f);
  const glm::vec2 floorCentre(t.x, t.z);
  test::addHorizontalSquare(scene, t.y, 4.0f, test::addMaterial(scene, floor), false, floorCentre);
  test::addBox(scene, place(t, j, glm::vec3(-1.2f, 0.0f, -0.5f)),
               place(t, j, glm::vec3(-0.2f, 1.0f, 0.5f)), test::addMaterial(scene, box));
  test::addBox(scene, place(t, j, glm::vec3(0.3f, 0.4f, -0.2f)),
               place(t, j, glm::vec3(1.3f, 1.1f, 0.8f)), test::addMaterial(scene, glass));
  test::addQuad(scene, place(t, j, glm::vec3(-2.5f, 0.0f, -1.5f)),
                place(t, j, glm::vec3(2.5f, 0.0f, -1.5f)),
                place(t, j, glm::vec3(2.5f, 2.2f, -1.6f)),
                place(t, j, glm::vec3(-2.5f, 2.2f, -1.6f)), test::addMaterial(scene, mirror));
  scene.lights.push_back(
      test::pointLight(place(t, j, glm::vec3(2.5f, 2.6f, 2.0f)), glm::vec3(9.0f), true));
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(-1.0f, -0.6f, -0.3f));
  sun.intensity = glm::vec3(0.5f);
  scene.lights.push_back(sun);
  scene.camera.position = place(t, j, glm::vec3(0.5f, 2.0f, 5.0f));
  scene.camera.lookAt = place(t, j, glm::vec3(0.0f, 0.4f, 0.0f));
  scene.camera.width = 128;
  scene.camera.height = 96;
  return scene;
}

RenderResult renderTranslated(glm::vec3 t, glm::vec3 j = glm::vec3(1.0f)) {
  const Scene scene = translatedScene(t, j);
  const SceneGeometry geometry(scene);
  RenderSettings settings = test::exactSettings(2);
  settings.maxDepth = 4;
  return render(scene, geometry, settings);
}

/// A pixel differs when a channel is off by more than 3 % of the brighter value (and by more
/// than one 8-bit step of linear radiance, so that near-black noise does not count).
int pixelsDifferingBy3Percent(const Image& a, const Image& b) {
  int differing = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    bool differs = false;
    for (int k = 0; k < 3; ++k) {
      const float x = a.rgb[i][k], y = b.rgb[i][k], d = std::fabs(x - y);
      differs = differs || (d > 0.03f * std::max(x, y) && d > 1.0f / 255.0f);
    }
    differing += differs;
  }
  return differing;
}

bool within1Percent(std::uint64_t count, std::uint64_t reference) {
  const double d = std::fabs(double(count) - double(reference));
  return d <= 0.01 * double(reference);
}

void printRow(const char* label, int differing, const RayCounts& r) {
  std::printf("%-30s %9d %9llu %9llu %9llu %9llu\n", label, differing,
              (unsigned long long)r.primary, (unsigned long long)r.shadow,
              (unsigned long long)r.reflection, (unsigned long long)r.refraction);
}

/// Renders the scene translated by distance·axis + `extra` for 10³, 10⁴, 10⁵ along x, y, z and
/// (1, 1, 1) and checks it against the untranslated one: at most `budget` of the pixels differ by
/// more than 3 %, the ray counts by kind within 1 %. Returns the most pixels any translation
/// changed.
int checkTranslations(glm::vec3 extra, glm::vec3 j, double budget) {
  const RenderResult reference = renderTranslated(glm::vec3(0.0f), j);
  const int pixels = int(reference.image.rgb.size());
  std::printf("%-30s %9s %9s %9s %9s %9s\n", "offset", "differing", "primary", "shadow", "reflect",
              "refract");
  printRow("0", 0, reference.rays);
  const glm::vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const char* axisNames[] = {"x", "y", "z", "(1,1,1)"};
  int worst = 0;
  for (const float distance : {1e3f, 1e4f, 1e5f})
    for (int a = 0; a < 4; ++a) {
      const RenderResult moved = renderTranslated(axes[a] * distance + extra, j);
      const int differing = pixelsDifferingBy3Percent(reference.image, moved.image);
      worst = std::max(worst, differing);
      char label[96];
      std::snprintf(label, sizeof label, "%.0e along %s + (%g, %g, %g)", double(distance),
                    axisNames[a], double(extra.x), double(extra.y), double(extra.z));
      printRow(label, differing, moved.rays);
      EXPECT_LE(differing, int(budget * pixels)) << label;
      EXPECT_EQ(moved.rays.primary, reference.rays.primary) << label;
      EXPECT_TRUE(within1Percent(moved.rays.shadow, reference.rays.shadow)) << label;
      EXPECT_TRUE(within1Percent(moved.rays.reflection, reference.rays.reflection)) << label;
      EXPECT_TRUE(within1Percent(moved.rays.refraction, reference.rays.refraction)) << label;
    }
  return worst;
}

// The geometry is traced in scene-local coordinates (SceneGeometry::origin): translated by a
// multiple of the origin's grid (here 8: the scene is 5.2 units wide), the local scene is the same
// floats, so the image is the same bits. Without them the 10⁵ renders lost shadows (the ray counts
// by kind changed by 30-70 %) and, once the offsets were fixed, still changed up to 4.9 % of the
// pixels through the rounding of hit points at 10⁵ (docs/exactness.md).
TEST(RenderTranslation, SceneTranslatedByMultiplesOfItsOriginGridRendersTheSameBits) {
  const RenderResult reference = renderTranslated(glm::vec3(0.0f));
  for (const glm::vec3 t : {glm::vec3(1e3f, 0.0f, 0.0f), glm::vec3(0.0f, 1e4f, 0.0f),
                            glm::vec3(0.0f, 0.0f, -1e5f), glm::vec3(1e5f)}) {
    const RenderResult moved = renderTranslated(t);
    EXPECT_TRUE(moved.image.rgb == reference.image.rgb)
        << "translated by " << t.x << " " << t.y << " " << t.z;
    EXPECT_EQ(moved.rays.total(), reference.rays.total());
  }
}

// Off the grid the local scene is the same one shifted by up to half the grid, exactly (the
// shift is a multiple of 1/128): what differs is the arithmetic near the origin.
TEST(RenderTranslation, SceneTranslatedOffItsOriginGridStaysWithinTheBudget) {
  checkTranslations(glm::vec3(0.3828125f, 1.7109375f, -2.9453125f), glm::vec3(1.0f), 0.003);
}

/// `scene` moved by −t in double: the floats a translation by t rounded its points to, shifted back
/// exactly to the origin (they are multiples of 1/128 there).
Scene movedBack(Scene scene, glm::vec3 t) {
  const auto back = [&](glm::vec3 p) { return glm::vec3(glm::dvec3(p) - glm::dvec3(t)); };
  for (Mesh& mesh : scene.meshes)
    for (glm::vec3& p : mesh.positions) p = back(p);
  for (Light& light : scene.lights) light.position = back(light.position);
  scene.camera.position = back(scene.camera.position);
  scene.camera.lookAt = back(scene.camera.lookAt);
  return scene;
}

// Scaled off the 1/128 grid, the translation rounds each vertex by its own amount (up to 1/256 at
// 10⁵, a tenth of a pixel here), which tilts faces and moves edges. That rounding is all that
// changes: the translated render is the same bits as a render at the origin of the rounded points
// moved back. What the rounding itself changes is printed, and held to 0.3 % of the pixels up to
// 10⁴ and 2 % at 10⁵ (1.0 % measured, along (1, 1, 1)).
TEST(RenderTranslation, FarFromTheOriginOnlyTheRoundingOfTheVerticesChangesTheImage) {
  const glm::vec3 scale(1.0123457f, 0.9876543f, 1.0314159f);
  const RenderResult reference = renderTranslated(glm::vec3(0.0f), scale);
  const int pixels = int(reference.image.rgb.size());
  const glm::vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (const float distance : {1e3f, 1e4f, 1e5f})
    for (const glm::vec3 axis : axes) {
      const glm::vec3 t = axis * distance;
      const Scene scene = translatedScene(t, scale);
      const RenderSettings settings = [] {
        RenderSettings s = test::exactSettings(2);
        s.maxDepth = 4;
        return s;
      }();
      const SceneGeometry geometry(scene);
      const RenderResult moved = render(scene, geometry, settings);
      const Scene back = movedBack(scene, t);
      const SceneGeometry backGeometry(back);
      const RenderResult control = render(back, backGeometry, settings);
      char label[96];
      std::snprintf(label, sizeof label, "%.0e along (%g, %g, %g)", double(distance),
                    double(axis.x), double(axis.y), double(axis.z));
      EXPECT_TRUE(moved.image.rgb == control.image.rgb) << label;
      const int differing = pixelsDifferingBy3Percent(reference.image, moved.image);
      printRow(label, differing, moved.rays);
      const double budget = distance <= 1e4f ? 0.003 : 0.02;
      EXPECT_LE(differing, int(budget * pixels)) << label;
    }
}

}  // namespace
}  // namespace kdtrace
