// Rays that cannot change the image are not traced (shadow rays of a light that adds exactly
// nothing, reflection and refraction rays of path weight zero), and the image stays bit-identical;
// --min-weight drops the rays below a path weight on purpose.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "kdtrace/error.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

using test::addBox;
using test::addHorizontalSquare;
using test::addMaterial;
using test::addQuad;
using test::material;
using test::mixedScene;

/// Bit for bit, so that +0 and -0 (or two NaNs) are told apart too.
void expectSameBits(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.rgb.size(), b.rgb.size()) << what;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    if (std::memcmp(&a.rgb[i], &b.rgb[i], sizeof(glm::vec3)) != 0) {
      ADD_FAILURE() << what << ": pixel " << i % std::size_t(a.width) << ","
                    << i / std::size_t(a.width) << " differs: (" << a.rgb[i].x << ", " << a.rgb[i].y
                    << ", " << a.rgb[i].z << ") vs (" << b.rgb[i].x << ", " << b.rgb[i].y << ", "
                    << b.rgb[i].z << ")";
      return;
    }
}

struct Both {
  RenderResult skipping, tracingAll;
};

Both renderBoth(const Scene& scene, RenderSettings settings, AcceleratorOptions accel = {}) {
  const SceneGeometry geometry(scene, accel);
  settings.skipZeroContribution = true;
  Both both{render(scene, geometry, settings), {}};
  settings.skipZeroContribution = false;
  both.tracingAll = render(scene, geometry, settings);
  return both;
}

RenderSettings jittered(int threads = 2) {
  RenderSettings s;
  s.spp = 3;
  s.threads = threads;
  s.tileSize = 8;
  s.seed = 7;
  return s;
}

TEST(RenderSkipping, ZeroContributionShadowRaysAreSkippedAndTheImageIsBitIdentical) {
  const Both both = renderBoth(mixedScene(), jittered());
  expectSameBits(both.skipping.image, both.tracingAll.image, "mixed scene");
  const RayCounts& a = both.skipping.rays;
  const RayCounts& b = both.tracingAll.rays;
  EXPECT_GT(a.skipped.shadow, 0u);  // the mirror and the zero-intensity light at least
  EXPECT_EQ(b.skipped.total(), 0u);
  // No path of weight zero here, so the skipped shadow rays had no descendants: exact counts.
  EXPECT_EQ(a.skipped.reflection + a.skipped.refraction, 0u);
  EXPECT_EQ(a.primary, b.primary);
  EXPECT_EQ(a.shadow + a.skipped.shadow, b.shadow);
  EXPECT_EQ(a.reflection, b.reflection);
  EXPECT_EQ(a.refraction, b.refraction);
  EXPECT_GT(a.refraction, 0u);
}

TEST(RenderSkipping, SpecularOnlySurfacesStillSendShadowRaysWhereTheyShine) {
  // Every light but the zero one lights the plate and the glass: where k_d = 0 and k_s > 0 the
  // highlight decides, so some of their shadow rays must remain (and the image above agrees).
  Scene scene = mixedScene();
  scene.lights.erase(scene.lights.begin() + 2);
  const Both both = renderBoth(scene, jittered(1));
  expectSameBits(both.skipping.image, both.tracingAll.image, "without the zero light");
  const RayCounts& a = both.skipping.rays;
  EXPECT_EQ(a.shadow + a.skipped.shadow, both.tracingAll.rays.shadow);
  // A matte-only copy: the floor's shadow rays alone. The mixed scene traces more than that.
  Scene matte = scene;
  for (Material& m : matte.materials)
    if (m.kd.x == 0.0f) m = material(glm::vec3(0.0f), glm::vec3(0.0f), 1.0f, m.kr, m.kt);
  const RenderResult matteOnly = renderBoth(matte, jittered(1)).skipping;
  EXPECT_GT(a.shadow, matteOnly.rays.shadow);
}

/// Camera between a red mirror floor and a green mirror ceiling: after the second bounce the
/// path weight is (1, 0, 0)·(0, 1, 0) = 0 in every channel.
Scene colouredMirrors(glm::vec3 floorKr, glm::vec3 ceilingKr) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.3f);
  scene.background = {0.4f, 0.5f, 0.6f};
  Material f = material(glm::vec3(0.1f), glm::vec3(0.0f), 8.0f, floorKr, glm::vec3(0.0f));
  Material c = material(glm::vec3(0.2f), glm::vec3(0.1f), 8.0f, ceilingKr, glm::vec3(0.0f));
  addHorizontalSquare(scene, 0.0f, 3.0f, addMaterial(scene, f));
  addHorizontalSquare(scene, 2.0f, 3.0f, addMaterial(scene, c), true);
  scene.lights.push_back(test::pointLight({0.5f, 1.0f, 0.2f}, glm::vec3(0.8f)));
  scene.camera.position = {0.0f, 1.0f, 2.5f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.width = 32;
  scene.camera.height = 24;
  return scene;
}

TEST(RenderSkipping, RaysOfPathWeightZeroAreSkippedAndTheImageIsBitIdentical) {
  RenderSettings s = jittered();
  s.maxDepth = 6;
  const Both both =
      renderBoth(colouredMirrors({1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}), s, test::bruteForce());
  expectSameBits(both.skipping.image, both.tracingAll.image, "red and green mirrors");
  const RayCounts& a = both.skipping.rays;
  const RayCounts& b = both.tracingAll.rays;
  EXPECT_GT(a.skipped.reflection, 0u);
  EXPECT_EQ(a.primary, b.primary);
  // A skipped ray's own descendants are neither traced nor counted.
  EXPECT_LT(a.reflection + a.skipped.reflection, b.reflection);
  EXPECT_LT(a.total(), b.total());
}

TEST(RenderSkipping, MinWeightAboveEveryPathIsDepthZeroAndBetweenBouncesIsDepthOne) {
  // Both mirrors reflect 0.9: path weights 0.9, 0.81, ... A minimum of 0.95 traces no secondary
  // ray (the depth-0 image), one of 0.85 the first bounce only (the depth-1 image), bit for bit.
  const Scene scene = colouredMirrors(glm::vec3(0.9f), glm::vec3(0.9f));
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s = jittered();
  s.maxDepth = 5;
  RenderSettings depth0 = s, depth1 = s;
  depth0.maxDepth = 0;
  depth1.maxDepth = 1;
  s.minWeight = 0.95f;
  const RenderResult none = render(scene, geometry, s);
  expectSameBits(none.image, render(scene, geometry, depth0).image, "min weight 0.95");
  EXPECT_EQ(none.rays.reflection, 0u);
  EXPECT_GT(none.rays.skipped.reflection, none.rays.primary / 2);  // most samples hit a mirror
  s.minWeight = 0.85f;
  const RenderResult one = render(scene, geometry, s);
  const RenderResult reference = render(scene, geometry, depth1);
  expectSameBits(one.image, reference.image, "min weight 0.85");
  EXPECT_EQ(one.rays.reflection, reference.rays.reflection);
  EXPECT_GT(one.rays.skipped.reflection, 0u);
}

TEST(RenderSkipping, ProjectScenesAreBitIdenticalWithAndWithoutSkipping) {
  const std::filesystem::path scenes = KDTRACE_SCENES_DIR;
  int rendered = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenes)) {
    if (entry.path().extension() != ".json") continue;
    Scene scene;
    try {
      scene = loadScene(entry.path());
    } catch (const InputError& e) {
      // Scenes that read the team's assets load only where ../shared/assets is.
      if (!std::filesystem::exists(KDTRACE_ASSETS_DIR)) continue;
      FAIL() << entry.path() << ": " << e.what();
    }
    RenderSettings s = jittered();
    s.spp = 1;
    s.width = 40;
    s.height = 30;
    const Both both = renderBoth(scene, s);
    expectSameBits(both.skipping.image, both.tracingAll.image, entry.path().string());
    EXPECT_EQ(both.skipping.rays.primary, both.tracingAll.rays.primary) << entry.path();
    ++rendered;
  }
  EXPECT_GE(rendered, 2);  // default.json and edges.json need no assets
}

}  // namespace
}  // namespace kdtrace
