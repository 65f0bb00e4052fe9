// Interpolated normals must not send secondary rays into the surface they leave.
#include <gtest/gtest.h>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// A mirror y = 0 whose vertex normals lean 17° against a grazing camera ray (as on the far side
/// of a tessellated sphere's silhouette), over a grey floor; the sky is white.
Scene leaningMirror(glm::vec3 kr, glm::vec3 kt) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(1.0f);
  scene.background = glm::vec3(1.0f);
  Material mirror = test::blackMaterial();
  mirror.kr = kr;
  mirror.kt = kt;
  test::addQuad(scene, {-10, 0, -50}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -50},
                test::addMaterial(scene, mirror));
  scene.meshes[0].normals.assign(4, glm::normalize(glm::vec3(0.0f, 1.0f, -0.3f)));
  Material grey = test::blackMaterial();
  grey.ka = glm::vec3(0.25f);
  test::addHorizontalSquare(scene, -1.0f, 100.0f, test::addMaterial(scene, grey));
  scene.camera.position = {0.0f, 0.5f, 10.0f};
  scene.camera.lookAt = scene.camera.position + glm::vec3(0.0f, -0.1f, -1.0f);
  scene.camera.width = scene.camera.height = 1;
  return scene;
}

TEST(RenderShadingNormal, GrazingReflectionStaysAboveTheSurface) {
  const Scene scene = leaningMirror(glm::vec3(1.0f), glm::vec3(0.0f));
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings settings = test::exactSettings();
  settings.maxDepth = 1;
  // Reflected about the leaning normal the ray would go down through the mirror to the floor.
  EXPECT_EQ(render(scene, geometry, settings).image.at(0, 0), glm::vec3(1.0f));
}

TEST(RenderShadingNormal, GrazingRefractionGoesThroughTheSurface) {
  const Scene scene = leaningMirror(glm::vec3(0.0f), glm::vec3(1.0f));
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings settings = test::exactSettings();
  settings.maxDepth = 1;
  // Refracted about the leaning normal the ray would stay above the surface and see the sky.
  EXPECT_EQ(render(scene, geometry, settings).image.at(0, 0), glm::vec3(0.25f));
}

}  // namespace
}  // namespace kdtrace
