// Instanced scenes against the same scenes flattened (each instance's transform applied to a copy
// of its meshes, in instance order, so that the triangle ids agree): the two-level tracer must give
// the same hits, surfaces and images, with mirroring and uneven scales among the transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "generated_meshes.h"
#include "kdtrace/error.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"
#include "scene/mesh_utils.h"

namespace kdtrace {
namespace {

Mesh toMesh(const test::IndexedMesh& m, int material) {
  Mesh mesh;
  mesh.name = m.name;
  for (const kdt::Vec3& p : m.positions) {
    mesh.positions.emplace_back(p.x, p.y, p.z);
    mesh.normals.push_back(glm::normalize(glm::vec3(p.x, p.y, p.z)));
  }
  for (const auto& t : m.triangles) mesh.triangles.emplace_back(t[0], t[1], t[2]);
  mesh.material = material;
  return mesh;
}

std::vector<glm::mat4> placements() {
  const glm::mat4 id(1.0f);
  return {glm::translate(id, {-1.5f, 0.6f, 0.0f}),
          glm::scale(glm::translate(id, {1.4f, 0.5f, 0.3f}), {-1.0f, 1.0f, 1.0f}),  // mirrored
          glm::scale(glm::rotate(glm::translate(id, {0.0f, 0.4f, -1.2f}), 0.7f, {0, 1, 0}),
                     {1.6f, 0.4f, 0.8f}),  // uneven
          glm::scale(glm::translate(id, {0.2f, 1.6f, 1.0f}), glm::vec3(0.3f))};
}

/// mixedScene's floor, mirror and glass box, flat, plus an icosphere of glass placed four times.
/// `flattened`: the same scene with the instances applied to copies.
Scene instancedScene(bool flattened) {
  Scene scene = test::mixedScene();
  const int glass = test::addMaterial(scene, test::material(glm::vec3(0.1f), glm::vec3(0.4f), 64.0f,
                                                            glm::vec3(0.1f), glm::vec3(0.8f)));
  const Mesh ball = toMesh(test::icosphere(2, 0.5f), glass);
  for (const glm::mat4& m : placements()) {
    if (flattened) {
      Mesh copy = ball;
      transformMesh(copy, m, "test");
      scene.meshes.push_back(std::move(copy));
    } else {
      if (scene.instances.empty()) {
        scene.meshes.push_back(ball);
        scene.meshes.back().instanced = true;
      }
      scene.instances.push_back({std::uint32_t(scene.meshes.size() - 1), 1, m});
    }
  }
  return scene;
}

TEST(Instancing, HitsAgreeWithTheFlattenedSceneOnRandomRays) {
  const Scene a = instancedScene(false), b = instancedScene(true);
  const SceneGeometry ga(a), gb(b);
  ASSERT_EQ(ga.triangleCount(), gb.triangleCount());
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> pos(-3.0f, 3.0f), dir(-1.0f, 1.0f);
  int hits = 0, differ = 0;
  const int rays = 20000;
  for (int i = 0; i < rays; ++i) {
    const kdt::Ray ray{{pos(rng), pos(rng) + 3.0f, pos(rng) + 3.0f},
                       {dir(rng), dir(rng), dir(rng)}};
    const kdt::Hit ha = ga.accelerator().intersect(ray, 0.0f, 1e30f);
    const kdt::Hit hb = gb.accelerator().intersect(ray, 0.0f, 1e30f);
    hits += ha.valid();
    const bool same =
        ha.valid() == hb.valid() &&
        (!ha.valid() || (ha.prim == hb.prim && std::fabs(ha.t - hb.t) <= 1e-4f * std::fabs(hb.t)));
    if (!same && ++differ <= 5)
      ADD_FAILURE() << "ray " << i << ": instanced prim " << ha.prim << " t " << ha.t
                    << ", flattened prim " << hb.prim << " t " << hb.t;
    EXPECT_EQ(ga.accelerator().occluded(ray, 0.0f, 1e30f),
              gb.accelerator().occluded(ray, 0.0f, 1e30f))
        << "ray " << i;
  }
  EXPECT_GT(hits, rays / 4);
  EXPECT_EQ(differ, 0);
}

TEST(Instancing, StreamQueriesGiveTheSingleRayAnswers) {
  const Scene scene = instancedScene(false);
  const SceneGeometry geometry(scene);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-3.0f, 3.0f), dir(-1.0f, 1.0f);
  std::vector<kdt::RayQuery> queries;
  for (int i = 0; i < 4096; ++i)
    queries.push_back(
        {{{pos(rng), pos(rng) + 3.0f, pos(rng) + 3.0f}, {dir(rng), dir(rng), dir(rng)}},
         0.0f,
         i % 3 == 0 ? 2.0f : 1e30f});
  std::vector<kdt::Hit> hits(queries.size());
  std::vector<std::uint8_t> blocked(queries.size());
  geometry.accelerator().intersectAll(queries, hits);
  geometry.accelerator().occludedAll(queries, blocked);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const kdt::RayQuery& q = queries[i];
    const kdt::Hit h = geometry.accelerator().intersect(q.ray, q.tMin, q.tMax);
    ASSERT_EQ(h.prim, hits[i].prim) << "query " << i;
    ASSERT_EQ(h.t, hits[i].t) << "query " << i;
    ASSERT_EQ(geometry.accelerator().occluded(q.ray, q.tMin, q.tMax), bool(blocked[i]))
        << "query " << i;
  }
}

TEST(Instancing, SurfacesMatchTheFlattenedOnesWithOutwardNormals) {
  const Scene a = instancedScene(false), b = instancedScene(true);
  const SceneGeometry ga(a), gb(b);
  int checked = 0;
  for (std::size_t k = 0; k < placements().size(); ++k) {
    const glm::vec3 centre(placements()[k][3]);
    std::mt19937 rng(100 + unsigned(k));
    std::uniform_real_distribution<float> dir(-1.0f, 1.0f);
    for (int i = 0; i < 500; ++i) {
      // From a point outside the instance towards its centre: the first hit is on its outside.
      const glm::vec3 d = glm::normalize(glm::vec3(dir(rng), dir(rng), dir(rng)));
      const glm::vec3 o = centre - 3.0f * d;
      const kdt::Ray ray{{o.x, o.y, o.z}, {d.x, d.y, d.z}};
      const kdt::Hit ha = ga.accelerator().intersect(ray, 0.0f, 1e30f);
      const kdt::Hit hb = gb.accelerator().intersect(ray, 0.0f, 1e30f);
      if (!ha.valid() || ha.prim != hb.prim || ha.prim < ga.triangleCount() - 4 * 320) continue;
      const SurfaceHit sa = ga.surface(ha), sb = gb.surface(hb);
      ++checked;
      EXPECT_EQ(sa.instance, (ha.prim - (ga.triangleCount() - 4 * 320)) / 320) << "ray " << i;
      EXPECT_EQ(sa.triangle, sb.triangle);
      if (sa.instance == k) {  // (a ray may start inside another instance)
        EXPECT_LT(glm::dot(sa.geometricNormal, d), 0.0f) << "instance " << k << " ray " << i;
        EXPECT_LT(glm::dot(sa.shadingNormal, d), 0.0f) << "instance " << k << " ray " << i;
      }
      EXPECT_GT(glm::dot(sa.geometricNormal, sb.geometricNormal), 0.9999f) << "instance " << k;
      EXPECT_GT(glm::dot(sa.shadingNormal, sb.shadingNormal), 0.9999f) << "instance " << k;
      EXPECT_LT(glm::length(sa.position - sb.position), 1e-5f) << "instance " << k;
    }
  }
  EXPECT_GT(checked, 800);
}

TEST(Instancing, RenderMatchesTheFlattenedScene) {
  const Scene a = instancedScene(false), b = instancedScene(true);
  const SceneGeometry ga(a), gb(b);
  RenderSettings settings = test::exactSettings(2);
  settings.width = 96;
  settings.height = 72;
  const RenderResult ra = render(a, ga, settings), rb = render(b, gb, settings);
  int differ = 0;
  for (std::size_t i = 0; i < ra.image.rgb.size(); ++i) {
    const glm::vec3 d = glm::abs(ra.image.rgb[i] - rb.image.rgb[i]);
    if (std::max({d.x, d.y, d.z}) > 2.0f / 255.0f) ++differ;
  }
  std::cout << differ << " of " << ra.image.rgb.size() << " pixels differ by more than 2/255; rays "
            << ra.rays.total() << " instanced, " << rb.rays.total() << " flattened\n";
  // Instanced hits are computed in object space, so t and the barycentrics round differently;
  // a pixel may change only where a refracted path grazes an edge.
  EXPECT_LE(differ, int(ra.image.rgb.size() / 200));
  EXPECT_NEAR(double(ra.rays.total()), double(rb.rays.total()), 0.005 * double(rb.rays.total()));
}

TEST(Instancing, EmbreeBottomLevelsGiveTheKdTreesImage) {
  if (!acceleratorAvailable(AcceleratorKind::Embree)) GTEST_SKIP() << "built without Embree";
  const Scene scene = instancedScene(false);
  AcceleratorOptions embree;
  embree.kind = AcceleratorKind::Embree;
  const SceneGeometry kd(scene), em(scene, embree);
  EXPECT_NE(em.accelerator().name().find("two levels"), std::string::npos);
  RenderSettings settings = test::exactSettings(2);
  const RenderResult a = render(scene, kd, settings), b = render(scene, em, settings);
  int differ = 0;
  for (std::size_t i = 0; i < a.image.rgb.size(); ++i) {
    const glm::vec3 d = glm::abs(a.image.rgb[i] - b.image.rgb[i]);
    differ += std::max({d.x, d.y, d.z}) > 2.0f / 255.0f;
  }
  // Embree's own triangle test rounds t and the barycentrics differently.
  std::cout << differ << " of " << a.image.rgb.size()
            << " pixels differ from Embree's by more than 2/255\n";
  EXPECT_LE(differ, int(a.image.rgb.size() / 50));
}

TEST(Instancing, TheAovsNameTheInstanceOfEachFirstHit) {
  const Scene scene = instancedScene(false);
  const SceneGeometry geometry(scene);
  RenderSettings settings = test::exactSettings(2);
  settings.aovs = true;
  const RenderResult r = render(scene, geometry, settings);
  const std::uint32_t flat = std::uint32_t(geometry.triangleCount() - 4 * 320);
  int instanced = 0;
  for (std::size_t i = 0; i < r.image.primId.size(); ++i) {
    const std::uint32_t id = r.image.primId[i];
    const std::uint32_t expected =
        (id == kdt::kNoHit || id < flat) ? SurfaceHit::kNotInstanced : (id - flat) / 320;
    ASSERT_EQ(r.image.instanceId[i], expected) << "pixel " << i << " triangle " << id;
    instanced += expected != SurfaceHit::kNotInstanced;
  }
  EXPECT_GT(instanced, 50);
}

TEST(Instancing, BadInstancesAreRefusedWithTheirIndex) {
  const auto refused = [](Scene scene, const std::string& what) {
    try {
      SceneGeometry geometry(scene);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const Scene good = instancedScene(false);
  Scene s = good;
  s.instances[1].objectToWorld[0][0] = std::nanf("");
  refused(s, "instance 1 has a transform that is not finite");
  s = good;
  s.instances[2].objectToWorld[1] = glm::vec4(0.0f);
  refused(s, "instance 2 has a singular transform");
  s = good;
  s.instances[0].objectToWorld[0][3] = 0.5f;
  refused(s, "instance 0 has a transform that is not affine");
  s = good;
  s.instances[3].firstMesh = 99;
  refused(s, "instance 3 places meshes that do not exist");
  s = good;
  s.instances[0].firstMesh = 0;
  refused(s, "which is not marked instanced");
}

}  // namespace
}  // namespace kdtrace
