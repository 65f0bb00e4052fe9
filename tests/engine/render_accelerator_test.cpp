// The tracer asks its questions through the Accelerator interface only: the kd-tree and brute
// force give the same picture.
#include <gtest/gtest.h>

#include <cmath>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

TEST(RenderAccelerator, KdTreeAndBruteForceRenderTheSameImage) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.1f);
  Material diffuse = test::blackMaterial();
  diffuse.ka = diffuse.kd = {0.6f, 0.5f, 0.4f};
  diffuse.ks = glm::vec3(0.3f);
  Material mirror = test::blackMaterial();
  mirror.kr = glm::vec3(0.8f);
  Material glass = test::blackMaterial();
  glass.kt = glm::vec3(0.9f);
  test::addHorizontalSquare(scene, 0.0f, 5.0f, test::addMaterial(scene, diffuse));
  // A staircase of boxes: many triangles at different depths for the tree to split.
  for (int i = 0; i < 6; ++i) {
    const float x = -2.5f + float(i) * 0.9f;
    const int material =
        test::addMaterial(scene, i % 3 == 0 ? diffuse : (i % 3 == 1 ? mirror : glass));
    test::addBox(scene, {x, 0.0f, -0.5f - 0.3f * float(i)},
                 {x + 0.7f, 0.4f + 0.3f * float(i), 0.3f}, material);
  }
  scene.lights.push_back(test::pointLight({1.0f, 4.0f, 3.0f}, glm::vec3(0.9f)));
  scene.camera.position = {0.5f, 2.5f, 6.0f};
  scene.camera.lookAt = {0.0f, 0.6f, 0.0f};
  scene.camera.width = 80;
  scene.camera.height = 60;
  RenderSettings settings;
  settings.threads = 2;
  settings.aovs = true;
  const SceneGeometry brute(scene, test::bruteForce());
  const SceneGeometry tree(scene, {});
  const Image a = render(scene, brute, settings).image, b = render(scene, tree, settings).image;
  // Both report the least t, and the least id among hits at that t, so they agree bit for bit,
  // even where the glass box's bottom face lies in the floor's plane.
  int differing = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const bool same =
        a.rgb[i] == b.rgb[i] && a.primId[i] == b.primId[i] &&
        (a.depth[i] == b.depth[i] || (std::isinf(a.depth[i]) && std::isinf(b.depth[i])));
    if (!same && ++differing <= 5)
      ADD_FAILURE() << "pixel " << i % 80 << "," << i / 80 << ": brute force prim " << a.primId[i]
                    << " red " << a.rgb[i].r << ", kd-tree prim " << b.primId[i] << " red "
                    << b.rgb[i].r;
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace kdtrace
