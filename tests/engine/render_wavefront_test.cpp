// The wavefront integrator (render/wavefront.h) traces the rays of the recursive one in another
// order and must give the same floats: the same images bit for bit, the same PNG bytes and the
// same ray counts, for every scene, sampling pattern and thread count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "kdtrace/progressive.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "render/wavefront.h"
#include "render/whitted.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

using test::addBox;
using test::addHorizontalSquare;
using test::addMaterial;
using test::addQuad;
using test::material;

std::string describe(const RenderSettings& s) {
  return "aa " + std::to_string(int(s.aa)) + ", spp " + std::to_string(s.spp) + ", threads " +
         std::to_string(s.threads) + ", filter " + std::to_string(int(s.filter)) + ", min weight " +
         std::to_string(s.minWeight) + ", depth " + std::to_string(s.maxDepth);
}

void expectSameBits(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.rgb.size(), b.rgb.size()) << what;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    if (std::memcmp(&a.rgb[i], &b.rgb[i], sizeof(glm::vec3)) != 0) {
      ADD_FAILURE() << what << ": pixel " << i % std::size_t(a.width) << ","
                    << i / std::size_t(a.width) << " is (" << a.rgb[i].x << ", " << a.rgb[i].y
                    << ", " << a.rgb[i].z << ") by the wavefront, (" << b.rgb[i].x << ", "
                    << b.rgb[i].y << ", " << b.rgb[i].z << ") by the recursion";
      return;
    }
}

void expectSameCounts(const RayCounts& a, const RayCounts& b, const std::string& what) {
  EXPECT_EQ(a.primary, b.primary) << what;
  EXPECT_EQ(a.shadow, b.shadow) << what;
  EXPECT_EQ(a.reflection, b.reflection) << what;
  EXPECT_EQ(a.refraction, b.refraction) << what;
  EXPECT_EQ(a.skipped.shadow, b.skipped.shadow) << what;
  EXPECT_EQ(a.skipped.reflection, b.skipped.reflection) << what;
  EXPECT_EQ(a.skipped.refraction, b.skipped.refraction) << what;
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expectSamePng(const Image& a, const Image& b, const std::string& what) {
  // Named by process, so that test runs in other checkouts on the machine do not share the files.
  const std::string id = std::to_string(::getpid());
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path pa = dir / ("kdtrace_wavefront_" + id + "_a.png");
  const std::filesystem::path pb = dir / ("kdtrace_wavefront_" + id + "_b.png");
  writeImage(pa, a);
  writeImage(pb, b);
  const std::string ba = fileBytes(pa), bb = fileBytes(pb);
  EXPECT_FALSE(ba.empty()) << what;
  EXPECT_TRUE(ba == bb) << what << ": the PNGs differ";
  std::filesystem::remove(pa);
  std::filesystem::remove(pb);
}

/// Renders `s` with both integrators and expects the same floats, PNG bytes and counts. Returns
/// the wavefront's counts.
RayCounts expectSameRender(const Scene& scene, const SceneGeometry& geometry, RenderSettings s,
                           const std::string& what, bool png = false) {
  s.integrator = Integrator::Wavefront;
  const RenderResult wavefront = render(scene, geometry, s);
  s.integrator = Integrator::Recursive;
  const RenderResult recursive = render(scene, geometry, s);
  const std::string where = what + " (" + describe(s) + ")";
  expectSameBits(wavefront.image, recursive.image, where);
  expectSameCounts(wavefront.rays, recursive.rays, where);
  if (png) expectSamePng(wavefront.image, recursive.image, where);
  return wavefront.rays;
}

/// Every sampling pattern (adaptive with enough samples to refine), at 1 and 2 threads, and with
/// a minimum path weight.
std::vector<RenderSettings> settingsMatrix(int width, int height) {
  std::vector<RenderSettings> all;
  for (int threads : {1, 2})
    for (AaPattern aa : {AaPattern::Grid, AaPattern::Jitter, AaPattern::Random,
                         AaPattern::LowDiscrepancy, AaPattern::Adaptive}) {
      RenderSettings s;
      s.width = width;
      s.height = height;
      s.aa = aa;
      s.spp = aa == AaPattern::Adaptive ? 12 : (aa == AaPattern::Grid ? 1 : 4);
      s.aaThreshold = 0.02f;
      s.threads = threads;
      s.tileSize = 16;
      s.seed = 11;
      all.push_back(s);
    }
  RenderSettings tent = all[1];
  tent.filter = PixelFilter::Tent;
  tent.spp = 3;  // not a multiple of four: packets straddle pixels
  all.push_back(tent);
  for (int threads : {1, 2}) {
    RenderSettings weighted = all[1];
    weighted.threads = threads;
    weighted.minWeight = 0.3f;
    all.push_back(weighted);
  }
  return all;
}

Light directional(glm::vec3 direction, glm::vec3 intensity) {
  Light l;
  l.type = Light::Type::Directional;
  l.direction = glm::normalize(direction);
  l.intensity = intensity;
  return l;
}

/// test::mixedScene (a matte floor, a coloured mirror, a glass box with a highlight, a specular
/// plate, point lights with and without falloff, a zero light, a light in the floor's tangent
/// plane) and a directional light: every kind of ray, skipped rays included.
Scene mixedScene() {
  Scene scene = test::mixedScene();
  scene.lights.push_back(directional({-0.3f, -1.0f, -0.4f}, glm::vec3(0.4f)));
  return scene;
}

/// A mirror floor under a mirror-and-Phong ceiling: paths bounce to the maximum depth.
Scene mirrorCorridor() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.2f);
  addHorizontalSquare(scene, 0.0f, 20.0f,
                      addMaterial(scene, material(glm::vec3(0.1f), glm::vec3(0.0f), 1.0f,
                                                  glm::vec3(0.8f), glm::vec3(0.0f))));
  addHorizontalSquare(scene, 2.0f, 20.0f,
                      addMaterial(scene, material({0.5f, 0.6f, 0.7f}, glm::vec3(0.4f), 8.0f,
                                                  glm::vec3(0.5f), glm::vec3(0.0f))),
                      true);
  scene.lights.push_back(test::pointLight({1.0f, 1.0f, 0.5f}, {0.9f, 0.8f, 0.7f}));
  scene.camera.position = {0.0f, 1.0f, 3.0f};
  scene.camera.lookAt = {0.0f, 0.8f, 0.0f};
  scene.camera.width = 40;
  scene.camera.height = 30;
  return scene;
}

/// The camera inside a glass slab looking up past the critical angle at the edge of the view:
/// refraction, total internal reflection and k_t folded into the reflected ray.
Scene glassSlab() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(1.0f);
  scene.background = glm::vec3(0.25f);
  Material below = test::blackMaterial(), above = test::blackMaterial();
  below.ka = {0.2f, 0.5f, 0.1f};
  above.ka = {0.9f, 0.1f, 0.3f};
  addHorizontalSquare(scene, 0.0f, 50.0f,
                      addMaterial(scene, material(glm::vec3(0.0f), glm::vec3(0.0f), 1.0f,
                                                  glm::vec3(0.1f), glm::vec3(0.8f))));
  addHorizontalSquare(scene, -3.0f, 50.0f, addMaterial(scene, below));
  addHorizontalSquare(scene, 2.0f, 50.0f, addMaterial(scene, above), true);
  scene.camera.position = {0.0f, -1.0f, 0.0f};
  scene.camera.lookAt = {0.7f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, 1.0f};
  scene.camera.fovY = 90.0f;
  scene.camera.width = scene.camera.height = 24;
  return scene;
}

/// A red mirror floor under a green mirror ceiling: after two bounces the path weight is zero.
Scene colouredMirrors() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.3f);
  scene.background = {0.4f, 0.5f, 0.6f};
  addHorizontalSquare(scene, 0.0f, 3.0f,
                      addMaterial(scene, material(glm::vec3(0.1f), glm::vec3(0.0f), 8.0f,
                                                  {1.0f, 0.0f, 0.0f}, glm::vec3(0.0f))));
  addHorizontalSquare(scene, 2.0f, 3.0f,
                      addMaterial(scene, material(glm::vec3(0.2f), glm::vec3(0.1f), 8.0f,
                                                  {0.0f, 1.0f, 0.0f}, glm::vec3(0.0f))),
                      true);
  scene.lights.push_back(test::pointLight({0.5f, 1.0f, 0.2f}, glm::vec3(0.8f)));
  scene.camera.position = {0.0f, 1.0f, 2.5f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.width = 32;
  scene.camera.height = 24;
  return scene;
}

TEST(RenderWavefront, AnalyticScenesAreBitIdenticalToTheRecursion) {
  const std::pair<const char*, Scene> scenes[] = {{"mixed", mixedScene()},
                                                  {"mirror corridor", mirrorCorridor()},
                                                  {"glass slab", glassSlab()},
                                                  {"coloured mirrors", colouredMirrors()}};
  for (const auto& [name, scene] : scenes) {
    const SceneGeometry geometry(scene);
    RayCounts total;
    for (const RenderSettings& s : settingsMatrix(scene.camera.width, scene.camera.height))
      total += expectSameRender(scene, geometry, s, name);
    EXPECT_GT(total.shadow + total.reflection + total.refraction, 0u) << name;
  }
}

TEST(RenderWavefront, DepthZeroAndDepthOneAreBitIdenticalToTheRecursion) {
  const Scene scene = mixedScene();
  const SceneGeometry geometry(scene);
  for (int depth : {0, 1}) {
    RenderSettings s = settingsMatrix(48, 36)[1];
    s.maxDepth = depth;
    const RayCounts c = expectSameRender(scene, geometry, s, "mixed");
    if (depth == 0) {
      EXPECT_EQ(c.reflection + c.refraction, 0u);
    }
  }
}

TEST(RenderWavefront, SkippingOffIsBitIdenticalToTheRecursion) {
  const Scene scene = colouredMirrors();
  const SceneGeometry geometry(scene);
  RenderSettings s = settingsMatrix(32, 24)[1];
  s.skipZeroContribution = false;
  const RayCounts c = expectSameRender(scene, geometry, s, "coloured mirrors, no skipping");
  EXPECT_EQ(c.skipped.total(), 0u);
}

TEST(RenderWavefront, BruteForceBatchesAreBitIdenticalToTheRecursion) {
  // The accelerator's default intersectAll / occludedAll (one query after another).
  const Scene scene = mixedScene();
  const SceneGeometry geometry(scene, test::bruteForce());
  expectSameRender(scene, geometry, settingsMatrix(48, 36)[4], "mixed, brute force");
}

TEST(RenderWavefront, ProjectScenesGiveByteIdenticalPngsAndCounts) {
  const std::filesystem::path scenes = KDTRACE_SCENES_DIR;
  int rendered = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenes)) {
    if (entry.path().extension() != ".json") continue;
    Scene scene;
    try {
      scene = loadScene(entry.path());
    } catch (const InputError& e) {
      // Scenes that read the team's assets load only where ../shared/assets is.
      if (!KDTRACE_HAVE_ASSETS) continue;
      FAIL() << entry.path() << ": " << e.what();
    }
    const SceneGeometry geometry(scene);
    for (const RenderSettings& s : settingsMatrix(64, 48))
      expectSameRender(scene, geometry, s, entry.path().filename().string(), true);
    ++rendered;
  }
  EXPECT_GE(rendered, KDTRACE_HAVE_ASSETS ? 6 : 2);  // default.json and edges.json need no assets
}

TEST(RenderWavefront, ProgressivePassesEqualTheOneShotRecursiveRender) {
  const Scene scene = mixedScene();
  const SceneGeometry geometry(scene);
  for (AaPattern aa : {AaPattern::Jitter, AaPattern::Adaptive}) {
    RenderSettings s = settingsMatrix(48, 36)[aa == AaPattern::Adaptive ? 4 : 1];
    s.spp = 12;
    s.integrator = Integrator::Recursive;
    const RenderResult oneShot = render(scene, geometry, s);
    s.integrator = Integrator::Wavefront;
    ProgressiveRender progressive(scene, geometry, s);
    for (int pass : {1, 3, 2, 100})
      if (!progressive.finished()) progressive.pass(pass);
    ASSERT_TRUE(progressive.finished());
    expectSameBits(progressive.image(), oneShot.image, "progressive " + describe(s));
    // An adaptive one-shot render traces each tile's apron again; the passes trace it once.
    if (aa != AaPattern::Adaptive)
      expectSameCounts(progressive.rays(), oneShot.rays, "progressive " + describe(s));
  }
}

/// Rays from random points inside the mixed scene in random directions, in no coherent order.
std::vector<kdt::Ray> randomRays(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<kdt::Ray> rays;
  while (rays.size() < n) {
    const glm::vec3 d(u(rng), u(rng), u(rng));
    if (glm::dot(d, d) < 1e-4f || glm::dot(d, d) > 1.0f) continue;
    const glm::vec3 dir = glm::normalize(d);
    rays.push_back({{2.5f * u(rng), 1.5f + 1.4f * u(rng), 2.5f * u(rng)}, {dir.x, dir.y, dir.z}});
  }
  return rays;
}

TEST(WavefrontIntegrator, RandomRayBatchesGetTheRecursiveRadianceAndCounts) {
  const Scene scene = mixedScene();
  const SceneGeometry geometry(scene);
  const std::vector<kdt::Ray> rays = randomRays(3001, 5);
  WavefrontBuffers buffers;  // reused across batches of every size
  for (int depth : {0, 2, 5})
    for (std::size_t size : {std::size_t(0), std::size_t(1), std::size_t(7), rays.size()}) {
      const WhittedIntegrator recursive(scene, geometry, depth);
      const WavefrontIntegrator wavefront(scene, geometry, depth);
      RayCounts a, b;
      std::vector<glm::vec3> got(size);
      wavefront.trace(std::span(rays).first(size), got, a, buffers);
      for (std::size_t i = 0; i < size; ++i) {
        const glm::vec3 want = recursive.trace(rays[i], 0, b);
        ASSERT_EQ(std::memcmp(&got[i], &want, sizeof want), 0)
            << "depth " << depth << ", batch " << size << ", ray " << i << ": (" << got[i].x << ", "
            << got[i].y << ", " << got[i].z << ") against (" << want.x << ", " << want.y << ", "
            << want.z << ")";
      }
      expectSameCounts(a, b, "depth " + std::to_string(depth) + ", batch " + std::to_string(size));
    }
}

}  // namespace
}  // namespace kdtrace
