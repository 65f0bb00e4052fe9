// The preview of instances shades as the tracer does (the in-code counterpart of
// scripts/viewer-e2e.sh's section 2): convex copies lit from near the camera, so that the trace
// has no shadow or reflection the preview lacks, textured and normal-mapped so that a mirrored
// copy looks mirrored. One sample per pixel is the pixel centre in both renderers.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "kdtrace/image_io.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "offscreen_gl.h"
#include "pixel_difference.h"
#include "scene/shapes.h"
#include "scene/tangents.h"

namespace kdtrace::ui {
namespace {

Texture checker() {
  Texture t;
  t.name = "checker";
  t.width = t.height = 16;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x)
      t.texels.push_back(((x / 2 + y / 4) % 2) ? glm::vec3(0.9f, 0.8f, 0.3f)
                                               : glm::vec3(0.2f, 0.4f, 0.8f));
  return t;
}

/// Bumps along u and along v, so that both the tangent and the bitangent (its handedness) matter.
Texture bumps() {
  Texture t;
  t.name = "bumps";
  t.linear = true;
  t.width = t.height = 32;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const float u = 6.2831853f * float(x) / 8.0f, v = 6.2831853f * float(y) / 16.0f;
      const glm::vec3 n = glm::normalize(glm::vec3(0.5f * std::sin(u), 0.6f * std::sin(v), 1.0f));
      t.texels.push_back(0.5f * (n + 1.0f));
    }
  return t;
}

/// Spheres side by side, one stored in world space and three placed: turned, mirrored in x and
/// turned, stretched unevenly. `mirror` false places the middle one unmirrored.
Scene spheres(bool mirror) {
  Scene s;
  s.camera.position = {0.0f, 0.8f, 8.0f};
  s.camera.lookAt = {0.0f, 0.0f, 0.0f};
  s.camera.fovY = 40.0f;
  s.camera.width = 320;
  s.camera.height = 240;
  s.ambient = glm::vec3(0.15f);
  s.background = {0.1f, 0.1f, 0.12f};
  Light light;
  light.position = {0.6f, 1.6f, 8.5f};
  light.intensity = {0.9f, 0.85f, 0.8f};
  s.lights = {light};
  s.textures = {checker(), bumps()};
  Material m;
  m.name = "mapped";
  m.ka = m.kd = glm::vec3(0.8f);
  m.ks = glm::vec3(0.0f);
  m.diffuseTexture = 0;
  m.normalTexture = 1;
  s.materials = {m};
  Mesh sphere = makeSphere(1.0f, 64);
  computeTangents(sphere);
  Mesh world = sphere;
  for (glm::vec3& p : world.positions) p = 0.5f * p + glm::vec3(0.0f, 1.4f, -1.0f);
  s.meshes.push_back(world);
  sphere.instanced = true;
  s.meshes.push_back(sphere);
  const glm::mat4 I(1.0f);
  const glm::mat4 turned = glm::rotate(glm::translate(I, {-2.4f, 0.0f, 0.0f}), 0.8f, {0, 1, 0});
  const glm::mat4 middle =
      glm::rotate(glm::scale(I, {mirror ? -1.0f : 1.0f, 1.0f, 1.0f}), 0.5f, {0, 1, 0});
  const glm::mat4 stretched = glm::scale(
      glm::rotate(glm::translate(I, {2.4f, 0.0f, 0.0f}), 0.3f, {0, 0, 1}), {1.2f, 0.7f, 0.9f});
  for (const glm::mat4& p : {turned, middle, stretched}) s.instances.push_back({1, 1, p});
  return s;
}

std::vector<std::uint32_t> trace(const Scene& scene) {
  const SceneGeometry geometry(scene);
  RenderSettings settings;
  settings.spp = 1;
  settings.aa = AaPattern::Grid;
  settings.threads = 2;
  const RenderResult r = render(scene, geometry, settings);
  std::vector<std::uint32_t> out;
  for (const glm::vec3& c : r.image.rgb) out.push_back(packRgba8(c));
  return out;
}

class InstancedPreviewTrace : public testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!haveGlContext(why)) GTEST_SKIP() << "no OpenGL context: " << why;
  }
};

TEST_F(InstancedPreviewTrace, PreviewOfMirroredAndStretchedCopiesMatchesTheTrace) {
  const Scene scene = spheres(true);
  const PixelDifference d = pixelDifference(renderPreview(scene), trace(scene));
  // As scripts/viewer-e2e.sh bounds a single sphere: mean under 2/255; and few pixels apart.
  EXPECT_LT(d.meanAbs, 0.5) << "preview against trace (" << glRendererName() << "): " << d.text();
  EXPECT_LT(d.fractionOver, 0.005) << "preview against trace: " << d.text();
}

TEST_F(InstancedPreviewTrace, TheMirrorIsVisibleInTheTrace) {
  // What the test above relies on: the textures make the mirrored copy differ from an unmirrored
  // one, so a preview that dropped the mirror would not match.
  const PixelDifference d = pixelDifference(trace(spheres(true)), trace(spheres(false)));
  EXPECT_GT(d.fractionOver, 0.02) << "mirrored against unmirrored trace: " << d.text();
}

}  // namespace
}  // namespace kdtrace::ui
