// `--accel embree` renders what the kd-tree renders: on a scene without edge-grazing rays every
// pixel sees the same triangle and the same colour up to the last bits of t (Embree's robust test
// and our watertight test round differently). Skips where the build has no Embree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kdtrace/error.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

/// A floor, a box, a mirror wall and a glass slab, seen with jittered samples: reflection,
/// refraction and shadow rays meet triangle interiors except at silhouettes. The boxes float just
/// above the floor: a face coplanar with the floor is a tie each structure may break its own way.
Scene boxScene() {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.1f);
  scene.background = {0.3f, 0.4f, 0.6f};
  Material matte = test::blackMaterial();
  matte.ka = matte.kd = {0.6f, 0.5f, 0.4f};
  matte.ks = glm::vec3(0.2f);
  matte.shininess = 16.0f;
  Material mirror = test::blackMaterial();
  mirror.kr = glm::vec3(0.8f);
  Material glass = test::blackMaterial();
  glass.ks = glm::vec3(0.4f);
  glass.shininess = 64.0f;
  glass.kt = glm::vec3(0.9f);
  glass.kr = glm::vec3(0.05f);
  test::addHorizontalSquare(scene, 0.0f, 8.0f, test::addMaterial(scene, matte));
  test::addBox(scene, {-1.5f, 0.05f, -1.0f}, {-0.3f, 1.2f, 0.2f}, test::addMaterial(scene, matte));
  test::addQuad(scene, {-4.0f, 0.0f, -3.0f}, {4.0f, 0.0f, -3.0f}, {4.0f, 3.0f, -3.0f},
                {-4.0f, 3.0f, -3.0f}, test::addMaterial(scene, mirror));
  test::addBox(scene, {0.4f, 0.05f, 0.0f}, {1.6f, 1.0f, 0.3f}, test::addMaterial(scene, glass));
  scene.lights.push_back(test::pointLight({2.0f, 4.0f, 3.0f}, glm::vec3(0.9f)));
  scene.camera.position = {0.3f, 1.8f, 5.0f};
  scene.camera.lookAt = {0.0f, 0.6f, 0.0f};
  scene.camera.width = 48;
  scene.camera.height = 36;
  return scene;
}

TEST(EmbreeAccelerator, RendersTheKdTreesImageOnASceneWithoutGrazingRays) {
  if (!acceleratorAvailable(AcceleratorKind::Embree)) GTEST_SKIP() << "built without Embree";
  const Scene scene = boxScene();
  RenderSettings s;
  s.spp = 2;
  s.threads = 2;
  s.aovs = true;
  const SceneGeometry kd(scene, {.kind = AcceleratorKind::KdTree});
  const SceneGeometry embree(scene, {.kind = AcceleratorKind::Embree});
  EXPECT_EQ(embree.accelerator().name(), "embree");
  const RenderResult a = render(scene, kd, s), b = render(scene, embree, s);
  EXPECT_EQ(a.rays.total(), b.rays.total());
  int differing = 0;
  for (std::size_t i = 0; i < a.image.rgb.size(); ++i) {
    EXPECT_EQ(a.image.primId[i], b.image.primId[i]) << "pixel " << i;
    for (int c = 0; c < 3; ++c)
      if (std::fabs(a.image.rgb[i][c] - b.image.rgb[i][c]) > 1e-4f) {
        ++differing;
        break;
      }
  }
  EXPECT_EQ(differing, 0);
}

TEST(EmbreeAccelerator, StreamsAnswerAsSingleRays) {
  if (!acceleratorAvailable(AcceleratorKind::Embree)) GTEST_SKIP() << "built without Embree";
  const Scene scene = boxScene();
  const SceneGeometry embree(scene, {.kind = AcceleratorKind::Embree});
  std::vector<kdt::RayQuery> queries;
  for (int i = 0; i < 600; ++i) {  // more than one stream chunk
    const float a = 0.01f * float(i);
    queries.push_back({{{0.3f, 1.8f, 5.0f}, {std::sin(a) * 0.3f, -0.3f, -std::cos(a)}},
                       0.0f,
                       i % 3 == 0 ? 4.0f : std::numeric_limits<float>::infinity()});
  }
  std::vector<kdt::Hit> hits(queries.size());
  std::vector<std::uint8_t> blocked(queries.size());
  embree.accelerator().intersectAll(queries, hits);
  embree.accelerator().occludedAll(queries, blocked);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const kdt::RayQuery& q = queries[i];
    const kdt::Hit one = embree.accelerator().intersect(q.ray, q.tMin, q.tMax);
    EXPECT_EQ(hits[i].prim, one.prim) << "ray " << i;
    EXPECT_EQ(hits[i].t, one.t) << "ray " << i;
    EXPECT_EQ(bool(blocked[i]), embree.accelerator().occluded(q.ray, q.tMin, q.tMax)) << i;
  }
}

TEST(EmbreeAccelerator, WithoutEmbreeTheKindIsRefusedNamingTheOption) {
  if (acceleratorAvailable(AcceleratorKind::Embree)) GTEST_SKIP() << "built with Embree";
  const Scene scene = boxScene();
  try {
    const SceneGeometry embree(scene, {.kind = AcceleratorKind::Embree});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--accel") << e.what();
  }
}

}  // namespace
}  // namespace kdtrace
