// The low-discrepancy and adaptive anti-aliasing patterns through the whole renderer: where
// adaptive sampling spends its samples, and images that do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "kdtrace/error.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render/adaptive.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

constexpr int kWidth = 40, kHeight = 30;

/// A camera looking down -z at the z = 0 plane; with `edge`, a bright quad covers the plane's left
/// part up to a slanted edge, on a black background.
Scene edgeScene(bool edge) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(1.0f);
  scene.background = glm::vec3(0.2f, 0.3f, 0.4f);
  Material white = test::blackMaterial();
  white.ka = glm::vec3(0.9f);
  if (edge) {
    scene.background = glm::vec3(0.0f);
    test::addQuad(scene, {-5.0f, -5.0f, 0.0f}, {0.3f, -5.0f, 0.0f}, {-0.3f, 5.0f, 0.0f},
                  {-5.0f, 5.0f, 0.0f}, test::addMaterial(scene, white));
  }
  scene.camera.position = {0.0f, 0.0f, 4.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.width = kWidth;
  scene.camera.height = kHeight;
  return scene;
}

RenderSettings adaptiveSettings(int spp, float threshold) {
  RenderSettings s;
  s.aa = AaPattern::Adaptive;
  s.spp = spp;
  s.aaThreshold = threshold;
  s.threads = 2;
  s.maxDepth = 0;
  s.tileSize = 64;  // one tile: no apron pixels traced twice, so ray counts are exact
  return s;
}

TEST(RenderAdaptive, FlatImageGetsOnlyTheFirstSamples) {
  const Scene scene = edgeScene(false);
  const SceneGeometry geometry(scene, test::bruteForce());
  const RenderResult r = render(scene, geometry, adaptiveSettings(64, 0.0f));
  EXPECT_EQ(r.rays.primary, std::uint64_t(4 * kWidth * kHeight));
  for (const glm::vec3& c : r.image.rgb) ASSERT_EQ(c, scene.background);
}

TEST(RenderAdaptive, OnlyPixelsNearTheEdgeGetMoreSamples) {
  const Scene scene = edgeScene(true);
  const SceneGeometry geometry(scene, test::bruteForce());
  const RenderResult r = render(scene, geometry, adaptiveSettings(64, 0.05f));
  const std::uint64_t first = 4 * kWidth * kHeight;
  // The slanted edge crosses each row in one or two pixels, which take all 64 samples; their
  // neighbours probe with 4 more. Far fewer than 64 samples everywhere.
  EXPECT_GE(r.rays.primary, first + 60 * kHeight) << r.rays.primary;
  EXPECT_LE(r.rays.primary, first + (2 * 60 + 4 * 4) * kHeight) << r.rays.primary;
  // A pixel far from the edge is exactly flat.
  EXPECT_EQ(r.image.at(2, kHeight / 2), glm::vec3(0.9f));
  EXPECT_EQ(r.image.at(kWidth - 3, kHeight / 2), glm::vec3(0.0f));
}

FirstPass flatPass(float v) {
  return {glm::vec3(4.0f * v), glm::vec3(v), glm::vec3(v)};
}

TEST(RenderAdaptive, OwnDisagreementRefinesFullyAndANeighboursOnlyProbes) {
  // A 3 × 3 block of first passes (4 samples each); the centre pixel is the one judged.
  std::vector<FirstPass> block(9, flatPass(0.5f));
  EXPECT_EQ(refinement(block, 3, 3, 1, 1, 4, 0.05f), Refinement::None);
  block[1] = flatPass(0.9f);  // the neighbour above is brighter
  EXPECT_EQ(refinement(block, 3, 3, 1, 1, 4, 0.05f), Refinement::Probe);
  EXPECT_EQ(refinement(block, 3, 3, 1, 1, 4, 0.5f), Refinement::None) << "contrast 0.29 < 0.5";
  block[1] = flatPass(0.5f);
  block[0] = flatPass(0.9f);  // a diagonal neighbour is not a 4-neighbour
  EXPECT_EQ(refinement(block, 3, 3, 1, 1, 4, 0.05f), Refinement::None);
  block[4].hi = glm::vec3(0.5f, 0.5f, 0.7f);  // one channel of the centre's own samples differs
  EXPECT_EQ(refinement(block, 3, 3, 1, 1, 4, 0.05f), Refinement::Full);
  EXPECT_EQ(refinement(block, 3, 3, 0, 0, 4, 0.05f), Refinement::Probe) << "corner pixel";
}

TEST(RenderAdaptive, ThresholdOneNeverRefinesAndZeroMatchesFullSobol) {
  const Scene scene = edgeScene(true);
  const SceneGeometry geometry(scene, test::bruteForce());
  const RenderResult never = render(scene, geometry, adaptiveSettings(16, 1.0f));
  EXPECT_EQ(never.rays.primary, std::uint64_t(4 * kWidth * kHeight));
  const RenderResult always = render(scene, geometry, adaptiveSettings(16, 0.0f));
  RenderSettings sobol = adaptiveSettings(16, 0.0f);
  sobol.aa = AaPattern::LowDiscrepancy;
  const RenderResult full = render(scene, geometry, sobol);
  for (std::size_t i = 0; i < full.image.rgb.size(); ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(always.image.rgb[i][c], full.image.rgb[i][c], 1e-6f) << "pixel " << i;
}

TEST(RenderAdaptive, ThresholdOutsideTheUnitIntervalIsRefused) {
  const Scene scene = edgeScene(false);
  const SceneGeometry geometry(scene, test::bruteForce());
  for (const float t : {-0.1f, 1.5f, std::numeric_limits<float>::quiet_NaN()})
    EXPECT_THROW(render(scene, geometry, adaptiveSettings(4, t)), InputError) << "threshold " << t;
}

TEST(RenderTentFilter, KeepsFlatImagesAndSoftensEdgesDeterministically) {
  const Scene flat = edgeScene(false);
  const SceneGeometry flatGeometry(flat, test::bruteForce());
  RenderSettings s = adaptiveSettings(16, 0.05f);
  s.aa = AaPattern::Jitter;
  s.filter = PixelFilter::Tent;
  for (const glm::vec3& c : render(flat, flatGeometry, s).image.rgb)
    ASSERT_LT(glm::length(c - flat.background), 1e-6f) << c.x << "," << c.y << "," << c.z;

  const Scene edge = edgeScene(true);
  const SceneGeometry geometry(edge, test::bruteForce());
  const Image tent = render(edge, geometry, s).image;
  s.threads = 1;
  s.tileSize = 7;
  const Image tentOneThread = render(edge, geometry, s).image;
  EXPECT_EQ(
      std::memcmp(tent.rgb.data(), tentOneThread.rgb.data(), tent.rgb.size() * sizeof(glm::vec3)),
      0);
  s.filter = PixelFilter::Box;
  const Image box = render(edge, geometry, s).image;
  // The tent reaches half a pixel further: more pixels are neither fully white nor black.
  const auto partial = [](const Image& im) {
    int n = 0;
    for (const glm::vec3& c : im.rgb) n += c.x > 0.01f && c.x < 0.89f;
    return n;
  };
  EXPECT_GT(partial(tent), partial(box)) << "tent " << partial(tent) << " box " << partial(box);
}

/// Floor, a box in front of a shadow-casting point light, a mirror: edges, shadows and reflections.
Scene busyScene() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.05f);
  scene.background = {0.1f, 0.2f, 0.3f};
  Material floor = test::blackMaterial();
  floor.ka = floor.kd = {0.6f, 0.6f, 0.5f};
  floor.kr = glm::vec3(0.2f);
  Material red = floor;
  red.kd = {0.8f, 0.2f, 0.2f};
  test::addHorizontalSquare(scene, 0.0f, 6.0f, test::addMaterial(scene, floor));
  test::addBox(scene, {-1.0f, 0.0f, -1.0f}, {0.5f, 1.5f, 0.5f}, test::addMaterial(scene, red));
  scene.lights.push_back(test::pointLight({2.0f, 4.0f, 3.0f}, glm::vec3(20.0f), true));
  scene.camera.position = {1.0f, 3.0f, 6.0f};
  scene.camera.lookAt = {0.0f, 0.5f, 0.0f};
  scene.camera.width = 37;  // not a multiple of the tile size
  scene.camera.height = 29;
  return scene;
}

class RenderAaThreads : public ::testing::TestWithParam<AaPattern> {};

TEST_P(RenderAaThreads, OneAndTwoThreadsGiveBitIdenticalImages) {
  const Scene scene = busyScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings settings;
  settings.aa = GetParam();
  settings.spp = 16;
  settings.seed = 4321;
  settings.tileSize = 16;
  settings.threads = 1;
  const RenderResult one = render(scene, geometry, settings);
  settings.threads = 2;
  const RenderResult two = render(scene, geometry, settings);
  settings.tileSize = 5;  // a different tiling too: tiles must not change the image either
  const RenderResult retiled = render(scene, geometry, settings);
  for (const RenderResult* other : {&two, &retiled}) {
    ASSERT_EQ(one.image.rgb.size(), other->image.rgb.size());
    EXPECT_EQ(std::memcmp(one.image.rgb.data(), other->image.rgb.data(),
                          one.image.rgb.size() * sizeof(glm::vec3)),
              0)
        << "aa " << int(settings.aa) << (other == &two ? " two threads" : " 5-pixel tiles");
  }
  // Same tiles, same rays; adaptive traces its apron pixels once per tile, so only the image is
  // independent of the tiling.
  EXPECT_EQ(one.rays.primary, two.rays.primary);
  EXPECT_EQ(one.rays.total(), two.rays.total());
}

INSTANTIATE_TEST_SUITE_P(NewPatterns, RenderAaThreads,
                         ::testing::Values(AaPattern::LowDiscrepancy, AaPattern::Adaptive));

}  // namespace
}  // namespace kdtrace
