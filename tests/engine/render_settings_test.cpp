// render(): refusing absurd settings, the control hooks, ray counts and AOVs.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>

#include "kdtrace/error.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// A lit floor filling the whole view of a camera 5 above it.
Scene floorScene(int width, int height) {
  Scene scene = test::emptyScene();
  Material m = test::blackMaterial();
  m.kd = glm::vec3(0.5f);
  test::addHorizontalSquare(scene, 0.0f, 100.0f, test::addMaterial(scene, m));
  scene.lights.push_back(test::pointLight({0.0f, 3.0f, 0.0f}, glm::vec3(1.0f)));
  scene.camera.position = {0.0f, 5.0f, 0.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.width = width;
  scene.camera.height = height;
  return scene;
}

struct BadSetting {
  const char* option;
  RenderSettings settings;
};

RenderSettings with(void (*edit)(RenderSettings&)) {
  RenderSettings s;
  edit(s);
  return s;
}

TEST(RenderSettingsValidation, AbsurdSettingsThrowInputErrorNamingTheOption) {
  const Scene scene = floorScene(8, 8);
  const SceneGeometry geometry(scene, test::bruteForce());
  const BadSetting cases[] = {
      {"--width", with([](RenderSettings& s) { s.width = -1; })},
      {"--width", with([](RenderSettings& s) { s.width = 70000; })},
      {"--height", with([](RenderSettings& s) { s.height = -5; })},
      {"--height", with([](RenderSettings& s) { s.height = 65537; })},
      {"--width", with([](RenderSettings& s) { s.width = s.height = 20000; })},  // > 2^28 pixels
      {"--spp", with([](RenderSettings& s) { s.spp = 0; })},
      {"--spp", with([](RenderSettings& s) { s.spp = 65537; })},
      {"--depth", with([](RenderSettings& s) { s.maxDepth = -1; })},
      {"--depth", with([](RenderSettings& s) { s.maxDepth = 65; })},
      {"--threads", with([](RenderSettings& s) { s.threads = -2; })},
      {"--tile-size", with([](RenderSettings& s) { s.tileSize = 0; })},
      {"--min-weight", with([](RenderSettings& s) { s.minWeight = -0.1f; })},
      {"--min-weight", with([](RenderSettings& s) { s.minWeight = std::nanf(""); })},
      {"--min-weight", with([](RenderSettings& s) { s.minWeight = 1.5f; })},
  };
  for (const BadSetting& c : cases) {
    try {
      render(scene, geometry, c.settings);
      ADD_FAILURE() << "no InputError for " << c.option << " (width " << c.settings.width
                    << ", height " << c.settings.height << ", spp " << c.settings.spp << ", depth "
                    << c.settings.maxDepth << ")";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), c.option) << e.what();
    }
  }
}

TEST(RenderSettingsValidation, ZeroSizeCameraIsRefusedAndDegenerateCameraToo) {
  Scene scene = floorScene(0, 8);
  const SceneGeometry geometry(scene, test::bruteForce());
  EXPECT_THROW(render(scene, geometry, {}), InputError);
  scene.camera.width = 8;
  scene.camera.lookAt = scene.camera.position;
  EXPECT_THROW(render(scene, geometry, {}), InputError);
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 1.0f, 0.0f};  // parallel to the view direction
  EXPECT_THROW(render(scene, geometry, {}), InputError);
}

TEST(RenderSettingsOverride, SettingsSizeOverridesTheCamera) {
  const Scene scene = floorScene(8, 6);
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.width = 13;
  const Image image = render(scene, geometry, s).image;
  EXPECT_EQ(image.width, 13);
  EXPECT_EQ(image.height, 6);
  EXPECT_EQ(image.rgb.size(), 13u * 6u);
}

TEST(RenderControlHooks, EveryTileIsReportedOnceAndProgressReachesTheTotal) {
  const Scene scene = floorScene(50, 37);
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.threads = 2;
  s.tileSize = 16;
  std::mutex mutex;
  std::vector<int> covered(50 * 37, 0);
  int lastDone = 0, total = 0, calls = 0;
  RenderControl control;
  control.tileDone = [&](const TileRect& r) {
    std::lock_guard lock(mutex);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) ++covered[y * 50 + x];
  };
  control.progress = [&](int done, int tiles, std::uint64_t) {
    std::lock_guard lock(mutex);
    lastDone = std::max(lastDone, done);
    total = tiles;
    ++calls;
  };
  const RenderResult result = render(scene, geometry, s, control);
  EXPECT_FALSE(result.cancelled);
  EXPECT_EQ(total, 4 * 3);
  EXPECT_EQ(calls, 12);
  EXPECT_EQ(lastDone, 12);
  for (int i = 0; i < 50 * 37; ++i) ASSERT_EQ(covered[i], 1) << "pixel " << i % 50 << "," << i / 50;
}

TEST(RenderControlHooks, TargetHoldsEachTileWhenItsCallbackRuns) {
  const Scene scene = floorScene(40, 24);
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.threads = 2;
  s.tileSize = 16;
  s.aovs = true;
  Image target;
  std::mutex mutex;
  std::vector<glm::vec3> seen(40 * 24, glm::vec3(-1.0f));
  RenderControl control;
  control.target = &target;
  control.tileDone = [&](const TileRect& r) {
    std::lock_guard lock(mutex);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) seen[y * 40 + x] = target.at(x, y);
  };
  const RenderResult result = render(scene, geometry, s, control);
  EXPECT_EQ(target.width, 40);
  EXPECT_EQ(target.rgb, result.image.rgb);
  EXPECT_EQ(target.depth, result.image.depth);
  EXPECT_EQ(seen, result.image.rgb);  // every tile was complete when reported
}

TEST(RenderControlHooks, CancelledRenderStopsAndSaysSo) {
  const Scene scene = floorScene(64, 64);
  const SceneGeometry geometry(scene, test::bruteForce());
  std::atomic<bool> cancel{false};
  int tiles = 0;
  RenderControl control;
  control.cancel = &cancel;
  control.tileDone = [&](const TileRect&) {
    ++tiles;
    cancel = true;  // after the first tile
  };
  RenderSettings s;
  s.threads = 1;
  s.tileSize = 8;
  const RenderResult result = render(scene, geometry, s, control);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(tiles, 1);
  EXPECT_LT(result.rays.primary, 64u * 64u);
}

TEST(RenderRayCounts, PrimaryAndShadowRaysAreCountedPerSample) {
  const Scene scene = floorScene(20, 10);
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.spp = 3;
  s.threads = 2;
  const RenderResult result = render(scene, geometry, s);
  EXPECT_EQ(result.rays.primary, 20u * 10u * 3u);
  EXPECT_EQ(result.rays.shadow, 20u * 10u * 3u);  // one light, every sample hits the lit floor
  EXPECT_EQ(result.rays.reflection + result.rays.refraction, 0u);
  EXPECT_GE(result.seconds, 0.0);
}

TEST(RenderAovs, DepthNormalAndIdOfThePixelCentreRay) {
  Scene scene = floorScene(9, 9);
  RenderSettings s;
  s.aovs = true;
  s.spp = 4;
  const SceneGeometry geometry(scene, test::bruteForce());
  const Image image = render(scene, geometry, s).image;
  ASSERT_EQ(image.depth.size(), 81u);
  EXPECT_FLOAT_EQ(image.depth[4 * 9 + 4], 5.0f);
  EXPECT_EQ(image.normal[4 * 9 + 4], glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_LT(image.primId[4 * 9 + 4], 2u);
  // Looking up at the sky: a miss everywhere.
  scene.camera.lookAt = {0.0f, 10.0f, 0.0f};
  const Image sky = render(scene, geometry, s).image;
  EXPECT_TRUE(std::isinf(sky.depth[40]));
  EXPECT_EQ(sky.primId[40], kdt::kNoHit);
  EXPECT_EQ(sky.normal[40], glm::vec3(0.0f));
  EXPECT_EQ(sky.at(4, 4), scene.background);
}

}  // namespace
}  // namespace kdtrace
