// kdtrace's closest hit against CGAL's exact answer on one mesh: random rays, and rays aimed
// exactly at shared edges and vertices from the side their triangles face (edge_rays.h). Used on
// the generated meshes (oracle_generated_test.cpp) and on the team's meshes
// (oracle_meshes_test.cpp); every size and the tally are printed.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <random>
#include <string>

#include "edge_rays.h"
#include "oracle_check.h"

namespace kdtrace::oracle {

/// Origins in the scene's box grown by half on each side; half the rays aimed at a random point
/// of a random triangle, half in a uniformly random direction.
inline std::vector<kdt::Ray> randomRays(const std::vector<kdt::Triangle>& tris, std::size_t count,
                                        std::uint32_t seed) {
  kdt::Aabb box;
  for (const kdt::Triangle& t : tris) box.extend(t.bounds());
  const kdt::Vec3 lo = box.lo - box.extent() * 0.5f, size = box.extent() * 2.0f;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::uniform_int_distribution<std::size_t> pick(0, tris.size() - 1);
  std::vector<kdt::Ray> rays;
  for (std::size_t i = 0; i < count; ++i) {
    const kdt::Vec3 org{lo.x + u(rng) * size.x, lo.y + u(rng) * size.y, lo.z + u(rng) * size.z};
    if (i % 2 == 0) {
      const kdt::Triangle& t = tris[pick(rng)];
      float a = u(rng), b = u(rng);
      if (a + b > 1.0f) a = 1.0f - a, b = 1.0f - b;
      rays.push_back({org, t.v0 + (t.v1 - t.v0) * a + (t.v2 - t.v0) * b - org});
    } else {
      rays.push_back({org, {n(rng), n(rng), n(rng)}});
    }
  }
  return rays;
}

/// Aimed rays, each confirmed exactly: CGAL must find every triangle of the edge or fan touched
/// at the target's t, or the construction is wrong.
inline std::vector<AimedRay> aimedRays(const std::vector<kdt::Triangle>& tris, std::size_t count,
                                       std::uint32_t seed, std::size_t& draws) {
  AimedRayMaker maker(tris, seed);
  std::vector<AimedRay> rays;
  draws = 0;
  while (rays.size() < count && draws < 50 * count) {
    ++draws;
    const std::optional<AimedRay> aimed = maker.next(rays.size() % 2 == 1, facesExactly);
    if (!aimed) continue;
    for (std::uint32_t t : aimed->triangles) {
      const ExactPlaneHit h = exactPlaneHit(tris[t], aimed->ray);
      EXPECT_TRUE(!h.inPlane && h.t == Q(1) / Q(aimed->tDenominator) && h.b0 >= 0 && h.b1 >= 0 &&
                  h.b2 >= 0)
          << "aimed ray misses triangle " << t << ": " << describe(aimed->ray);
    }
    rays.push_back(*aimed);
  }
  return rays;
}

struct MeshCheck {
  std::size_t randomRays = 0, edgeRays = 0, vertexRays = 0;
};

/// Checks the three properties of oracle_check.h on `randomCount` random and up to `aimedCount`
/// edge/vertex rays (half each); returns how many of each were checked.
inline MeshCheck checkMesh(const std::string& name, const std::vector<kdt::Triangle>& tris,
                           std::size_t randomCount, std::size_t aimedCount) {
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  const kdt::KdTree tree(tris);
  kdt::Config mtConfig;
  mtConfig.triangleTest = kdt::TriangleTest::MollerTrumbore;
  const kdt::KdTree mtTree(tris, mtConfig);
  const ExactOracle oracle(tris);

  Tally random;
  for (const kdt::Ray& ray : randomRays(tris, randomCount, 51))
    check(oracle, tris, ray, tree.intersect(ray, 0.0f, kInfinity), random);

  std::size_t draws = 0;
  const std::vector<AimedRay> aimed = aimedRays(tris, aimedCount, 52, draws);
  Tally edges;
  std::size_t mtLeaks = 0, vertexRays = 0;
  for (const AimedRay& a : aimed) {
    const kdt::Hit got = tree.intersect(a.ray, 0.0f, kInfinity);
    check(oracle, tris, a.ray, got, edges);
    vertexRays += a.vertex;
    // The target is touched at tTarget, so any answer beyond it passed through the surface.
    const kdt::Hit mt = mtTree.intersect(a.ray, 0.0f, kInfinity);
    mtLeaks += !mt.valid() || double(mt.t) > a.tTarget * (1.0 + 1e-5);
  }
  std::cout << name << " (" << tris.size() << " triangles)\n  random: " << random.summary()
            << "\n  edge/vertex (" << aimed.size() - vertexRays << " edge + " << vertexRays
            << " vertex rays, of " << draws << " draws exact and facing): " << edges.summary()
            << "\n  Moller-Trumbore leaks on the same edge/vertex rays: " << mtLeaks << "\n";
  EXPECT_GE(aimed.size(), aimedCount / 2) << name << ": too few exact aimed rays could be made";
  EXPECT_EQ(edges.exactHits, aimed.size()) << name;
  EXPECT_EQ(random.leaks + edges.leaks, 0u) << name;
  EXPECT_EQ(random.tErrors + edges.tErrors, 0u) << name;
  EXPECT_EQ(random.falseHits + edges.falseHits, 0u) << name;
  return {random.rays, aimed.size() - vertexRays, vertexRays};
}

}  // namespace kdtrace::oracle
