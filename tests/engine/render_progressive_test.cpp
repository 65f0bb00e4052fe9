// Progressive rendering: an image built pass by pass equals the one-shot render() bit for bit, for
// every anti-aliasing pattern, filter and thread count, and a cancelled pass changes nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <string>
#include <vector>

#include "kdtrace/error.h"
#include "kdtrace/progressive.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// Edges, hard shadows, a mirror and a glass box: every sample position matters somewhere.
Scene testScene() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.1f);
  scene.background = glm::vec3(0.2f, 0.3f, 0.5f);
  Material floor = test::blackMaterial();
  floor.ka = floor.kd = glm::vec3(0.7f, 0.6f, 0.5f);
  Material mirror = test::blackMaterial();
  mirror.kd = glm::vec3(0.2f);
  mirror.kr = glm::vec3(0.7f);
  Material glass = test::blackMaterial();
  glass.ks = glm::vec3(0.5f);
  glass.kt = glm::vec3(0.8f);
  glass.ior = 1.5f;
  test::addHorizontalSquare(scene, 0.0f, 3.0f, test::addMaterial(scene, floor));
  test::addBox(scene, {-1.2f, 0.0f, -0.5f}, {-0.2f, 1.3f, 0.5f}, test::addMaterial(scene, mirror));
  test::addBox(scene, {0.3f, 0.0f, -0.2f}, {1.1f, 0.7f, 0.6f}, test::addMaterial(scene, glass));
  scene.lights.push_back(test::pointLight({2.0f, 4.0f, 3.0f}, glm::vec3(0.9f)));
  scene.camera.position = {0.5f, 2.0f, 4.0f};
  scene.camera.lookAt = {0.0f, 0.4f, 0.0f};
  scene.camera.width = 37;
  scene.camera.height = 23;
  return scene;
}

std::string describe(const RenderSettings& s, const std::vector<int>& passes) {
  std::string out = "aa " + std::to_string(int(s.aa)) + ", spp " + std::to_string(s.spp) +
                    ", threads " + std::to_string(s.threads) + ", filter " +
                    std::to_string(int(s.filter)) + ", passes";
  for (int p : passes) out += " " + std::to_string(p);
  return out;
}

/// Renders `s` pass by pass with the given pass sizes (the last repeated until done).
Image progressive(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& s,
                  const std::vector<int>& passes) {
  ProgressiveRender pr(scene, geometry, s);
  for (std::size_t i = 0; !pr.finished(); ++i) {
    const PassResult r = pr.pass(passes[std::min(i, passes.size() - 1)]);
    EXPECT_FALSE(r.cancelled);
    EXPECT_GT(r.samplesAfter, r.samplesBefore);
  }
  return pr.image();
}

void expectBitIdentical(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.rgb.size(), b.rgb.size()) << what;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.rgb[i], &b.rgb[i], sizeof(glm::vec3)), 0)
        << what << ": pixel " << i % a.width << "," << i / a.width << " is (" << a.rgb[i].x << ","
        << a.rgb[i].y << "," << a.rgb[i].z << ") pass by pass, (" << b.rgb[i].x << "," << b.rgb[i].y
        << "," << b.rgb[i].z << ") in one shot";
}

class ProgressiveEqualsOneShot : public ::testing::TestWithParam<AaPattern> {};

TEST_P(ProgressiveEqualsOneShot, ForEveryPassScheduleFilterAndThreadCount) {
  const Scene scene = testScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  const std::vector<std::vector<int>> schedules = {{1}, {2, 1, 3}, {5}, {100}};
  for (int threads : {1, 2})
    for (int spp : {1, 7, 12})
      for (PixelFilter filter : {PixelFilter::Box, PixelFilter::Tent}) {
        RenderSettings s;
        s.aa = GetParam();
        s.spp = spp;
        s.threads = threads;
        s.filter = filter;
        s.seed = 17;
        s.tileSize = 8;
        s.aaThreshold = 0.02f;
        const Image oneShot = render(scene, geometry, s).image;
        for (const std::vector<int>& passes : schedules)
          expectBitIdentical(progressive(scene, geometry, s, passes), oneShot, describe(s, passes));
      }
}

std::string patternName(const ::testing::TestParamInfo<AaPattern>& info) {
  static const char* const kNames[] = {"Grid", "Jitter", "Random", "Sobol", "Adaptive"};
  return kNames[int(info.param)];
}

INSTANTIATE_TEST_SUITE_P(AllPatterns, ProgressiveEqualsOneShot,
                         ::testing::Values(AaPattern::Grid, AaPattern::Jitter, AaPattern::Random,
                                           AaPattern::LowDiscrepancy, AaPattern::Adaptive),
                         patternName);

TEST(ProgressiveRender, CropAndAovsMatchTheOneShotRender) {
  const Scene scene = testScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  for (AaPattern aa : {AaPattern::Jitter, AaPattern::Adaptive}) {
    RenderSettings s;
    s.aa = aa;
    s.spp = 9;
    s.threads = 2;
    s.tileSize = 8;
    s.aovs = true;
    s.crop = {5, 3, 29, 20};
    const Image oneShot = render(scene, geometry, s).image;
    const Image passes = progressive(scene, geometry, s, {2});
    expectBitIdentical(passes, oneShot, describe(s, {2}) + ", crop");
    EXPECT_EQ(passes.primId, oneShot.primId);
    EXPECT_EQ(passes.instanceId, oneShot.instanceId);
    EXPECT_EQ(std::memcmp(passes.depth.data(), oneShot.depth.data(), passes.depth.size() * 4), 0);
  }
}

TEST(ProgressiveRender, CancelledPassLeavesTheImageAsBefore) {
  const Scene scene = testScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.spp = 6;
  s.threads = 2;
  s.tileSize = 8;
  ProgressiveRender pr(scene, geometry, s);
  ASSERT_FALSE(pr.pass(2).cancelled);
  const Image before = pr.image();
  const std::atomic<bool> cancel{true};
  RenderControl control;
  control.cancel = &cancel;
  const PassResult r = pr.pass(2, control);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(pr.samplesDone(), 2);
  expectBitIdentical(pr.image(), before, "after a cancelled pass");
  // A deadline already past cancels the same way.
  EXPECT_TRUE(pr.pass(2, {}, ProgressiveRender::Clock::now()).cancelled);
  while (!pr.finished()) ASSERT_FALSE(pr.pass(3).cancelled);
  expectBitIdentical(pr.image(), render(scene, geometry, s).image, "finished after a cancel");
}

TEST(ProgressiveRender, AdaptiveFirstPassTakesTheFirstFourSamples) {
  const Scene scene = testScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.aa = AaPattern::Adaptive;
  s.spp = 16;
  s.threads = 1;
  s.tileSize = 64;  // one tile, no apron traced twice: the ray count is exact
  s.maxDepth = 0;
  ProgressiveRender pr(scene, geometry, s);
  const PassResult r = pr.pass(1);
  EXPECT_EQ(r.samplesAfter, 4);
  EXPECT_EQ(r.rays.primary, std::uint64_t(4 * 37 * 23));
}

TEST(ProgressiveRender, RefusesTheSettingsRenderRefuses) {
  const Scene scene = testScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings s;
  s.spp = 0;
  EXPECT_THROW(ProgressiveRender(scene, geometry, s), InputError);
}

}  // namespace
}  // namespace kdtrace
