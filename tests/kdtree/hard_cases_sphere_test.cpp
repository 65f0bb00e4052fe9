// Embree's verify.cpp WatertightTest, kdtrace's version: a closed tessellated sphere far from the
// origin, where a float's ulp (1/64 at 2·10^5) is a quarter of a triangle, and rays from its
// centre in every direction. A closed surface around the origin cannot be missed; the failure
// budget is zero for the watertight test. Möller–Trumbore's misses are printed for comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

/// A UV sphere: `segments` around, `segments` from pole to pole, one vertex per pole, every vertex
/// rounded to float once and shared by its triangles, so the mesh is closed in float.
std::vector<Triangle> uvSphere(Vec3 centre, double radius, int segments) {
  auto vertex = [&](int ring, int seg) {
    const double theta = std::numbers::pi * ring / segments;
    const double phi = 2.0 * std::numbers::pi * (seg % segments) / segments;
    const double s = (ring == 0 || ring == segments) ? 0.0 : std::sin(theta);
    return Vec3{float(centre.x + radius * s * std::cos(phi)),
                float(centre.y + radius * s * std::sin(phi)),
                float(centre.z + radius * std::cos(theta))};
  };
  std::vector<Triangle> tris;
  for (int ring = 0; ring < segments; ++ring)
    for (int seg = 0; seg < segments; ++seg) {
      const Vec3 a = vertex(ring, seg), b = vertex(ring + 1, seg), c = vertex(ring + 1, seg + 1),
                 d = vertex(ring, seg + 1);
      if (ring != 0) tris.push_back({a, b, d});
      if (ring != segments - 1) tris.push_back({b, c, d});
    }
  return tris;
}

struct SphereMisses {
  std::size_t watertight = 0, occluded = 0, mollerTrumbore = 0;
};

SphereMisses traceFromCentre(Vec3 centre, std::size_t rays, std::uint32_t seed) {
  const std::vector<Triangle> tris = uvSphere(centre, 2.0, 200);
  const KdTree tree(tris);
  Config mt;
  mt.triangleTest = TriangleTest::MollerTrumbore;
  const KdTree mtTree(tris, mt);
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  SphereMisses misses;
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < rays; ++i) {
    const Ray ray{centre, {n(rng), n(rng), n(rng)}};
    if (!tree.intersect(ray, 0.0f, inf).valid() && ++misses.watertight <= 5)
      ADD_FAILURE() << "miss: " << str(ray, 0.0f, inf);
    misses.occluded += !tree.occluded(ray, 0.0f, inf);
    misses.mollerTrumbore += !mtTree.intersect(ray, 0.0f, inf).valid();
  }
  return misses;
}

/// Sized for CI: 2·10^5 rays (the 10^6 passes too: run with
/// --gtest_also_run_disabled_tests).
TEST(HardCases, WatertightTestSphereFarFromOriginHasZeroMisses) {
  const std::size_t rays = 200000;
  const SphereMisses m = traceFromCentre({148376.0f, 1234.0f, -223423.0f}, rays, 71);
  std::cout << rays << " rays from the centre: watertight misses " << m.watertight
            << ", occluded misses " << m.occluded << ", Moller-Trumbore misses " << m.mollerTrumbore
            << "\n";
  EXPECT_EQ(m.watertight, 0u);
  EXPECT_EQ(m.occluded, 0u);
}

TEST(HardCases, DISABLED_WatertightTestSphereFarFromOriginMillionRays) {
  const SphereMisses m = traceFromCentre({148376.0f, 1234.0f, -223423.0f}, 1000000, 72);
  std::cout << "10^6 rays: watertight misses " << m.watertight << ", Moller-Trumbore misses "
            << m.mollerTrumbore << "\n";
  EXPECT_EQ(m.watertight + m.occluded, 0u);
}

}  // namespace
}  // namespace kdt::testing
