// Exact edge and vertex rays aimed at instanced copies of a closed mesh (rotated, scaled by 10^-3
// and 10^3, mirrored and unevenly scaled, translated to 10^5): built and confirmed exactly in the
// mesh's object space (edge_rays.h, CGAL), then mapped to world space by the instance's transform
// and traced through the two-level tracer, which maps them back. The transforms round, so the ray
// traced is not the one aimed; but it passes within rounding of a shared edge or vertex of a closed
// mesh, so it must hit the copy, and first on a face turned towards it: a convex mesh seen from
// outside shows no back face unless the ray slipped through (docs/instancing.md, "Exactness").
// The hit's t is also checked against the target's.
// Möller–Trumbore on the same rays is the control: it leaks.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <glm/gtc/matrix_transform.hpp>

#include "generated_meshes.h"
#include "kdtrace/scene_geometry.h"
#include "mesh_check.h"

namespace kdtrace::oracle {
namespace {

Scene instancedCopy(const test::IndexedMesh& m, const glm::mat4& objectToWorld) {
  Scene scene;
  Mesh mesh;
  mesh.name = m.name;
  for (const kdt::Vec3& p : m.positions) mesh.positions.emplace_back(p.x, p.y, p.z);
  for (const auto& t : m.triangles) mesh.triangles.emplace_back(t[0], t[1], t[2]);
  mesh.instanced = true;
  scene.meshes.push_back(std::move(mesh));
  scene.instances.push_back({0, 1, objectToWorld});
  return scene;
}

struct Leaks {
  std::size_t rays = 0, leaks = 0, mtLeaks = 0, farFromTarget = 0;
};

/// A miss, or a first hit on a face turned away from the ray: it went through the surface.
bool leaked(const SceneGeometry& geometry, const kdt::Hit& hit, glm::vec3 d) {
  return !hit.valid() || glm::dot(geometry.surface(hit).geometricNormal, d) >= 0.0f;
}

/// Traces `aimed` (object space) mapped by `m` through both triangle tests; a ray leaks when it
/// misses the copy or first hits it beyond the target's t (it passed through the surface).
Leaks traceAimed(const Scene& scene, const std::vector<AimedRay>& aimed, const glm::mat4& m) {
  const SceneGeometry watertight(scene);
  AcceleratorOptions mt;
  mt.triangleTest = kdt::TriangleTest::MollerTrumbore;
  const SceneGeometry moller(scene, mt);
  Leaks out;
  for (const AimedRay& a : aimed) {
    // Mapped straight into the scene's local coordinates (the translation less the scene-local
    // origin, in double), as a ray generated in the scene would be: a world-space float origin
    // at 10^5 would be rounded to 1/128 before the tracer saw it.
    glm::mat4 toLocal = m;
    toLocal[3] =
        glm::vec4(glm::vec3(glm::dvec3(glm::vec3(m[3])) - glm::dvec3(watertight.origin())), 1.0f);
    const glm::vec3 local =
        glm::vec3(toLocal * glm::vec4(a.ray.org.x, a.ray.org.y, a.ray.org.z, 1.0f));
    const glm::vec3 d = glm::mat3(m) * glm::vec3(a.ray.dir.x, a.ray.dir.y, a.ray.dir.z);
    const kdt::Ray ray{{local.x, local.y, local.z}, {d.x, d.y, d.z}};
    const kdt::Hit w = watertight.accelerator().intersect(ray, 0.0f, 1e30f);
    const kdt::Hit t = moller.accelerator().intersect(ray, 0.0f, 1e30f);
    ++out.rays;
    const bool leak = leaked(watertight, w, d);
    out.leaks += leak;
    out.mtLeaks += leaked(moller, t, d);
    // t is the object-space t (the direction is mapped, not renormalised); 10^-3 of it allows for
    // the transforms' rounding.
    out.farFromTarget += !leak && double(w.t) > a.tTarget * (1.0 + 1e-3);
    if (leak && out.leaks <= 3)
      ADD_FAILURE() << "leak: " << describe(ray) << " hit " << w.valid() << " t " << w.t
                    << ", target t " << a.tTarget;
  }
  return out;
}

TEST(OracleInstanced, EdgeAndVertexRaysAtTransformedCopiesDoNotLeak) {
  const test::IndexedMesh mesh = test::icosphere(4);
  const std::vector<kdt::Triangle> soup = mesh.soup();
  std::size_t draws = 0;
  const std::vector<AimedRay> aimed = aimedRays(soup, 6000, 61, draws);
  ASSERT_GE(aimed.size(), 3000u);
  const glm::mat4 id(1.0f);
  const glm::mat4 turn = glm::rotate(id, 0.83f, glm::normalize(glm::vec3(0.3f, 1.0f, -0.4f)));
  const std::vector<std::pair<std::string, glm::mat4>> transforms = {
      {"rotated", turn},
      {"scaled by 1e-3", glm::scale(turn, glm::vec3(1e-3f))},
      {"scaled by 1e3", glm::scale(turn, glm::vec3(1e3f))},
      {"mirrored, uneven", glm::scale(turn, {-1.0f, 0.3f, 2.5f})},
      {"translated to 1e5", glm::translate(id, glm::vec3(1e5f, -1e5f, 1e5f)) * turn},
      {"translated to 1e5 + 0.3, scaled by 1e-3",
       glm::scale(glm::translate(id, glm::vec3(100000.3f)) * turn, glm::vec3(1e-3f))}};
  std::size_t mtLeaks = 0;
  for (const auto& [name, m] : transforms) {
    const Leaks l = traceAimed(instancedCopy(mesh, m), aimed, m);
    std::cout << name << ": " << l.rays << " aimed rays, " << l.leaks << " leaks, "
              << l.farFromTarget
              << " hits beyond 1.001 x the target's t (Moller-Trumbore leaks: " << l.mtLeaks
              << ")\n";
    EXPECT_EQ(l.leaks, 0u) << name;
    EXPECT_EQ(l.farFromTarget, 0u) << name;
    mtLeaks += l.mtLeaks;
  }
  // The control: the same rays do find the holes of a test that is not watertight.
  EXPECT_GT(mtLeaks, 0u);
}

}  // namespace
}  // namespace kdtrace::oracle
