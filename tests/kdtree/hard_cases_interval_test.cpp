// The reported t, as a float, is what the query's interval and the "closest" of closest hit are
// about. The watertight test once checked the range by comparing t·det with tMax·|det|
// before dividing (docs/kdtree.md, "The order of closest hits"), and the rounding of the two sides
// let through hits whose t, once divided, lay an ulp outside [tMin, tMax]: a brute-force loop that
// narrows tMax to each hit then kept a later triangle an ulp farther than an earlier one. Coplanar
// overlapping faces (a box standing on a floor) turn that ulp into a different surface, and so into
// a different colour.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// For each hit at t: the query [tMin, t⁻] (t⁻ the float below t) and [t⁺, ∞) return a miss or a
/// hit inside them, from the tree and from the triangle test alone. Budget: zero hits outside.
TEST(HardCases, ReportedTLiesWithinTheQueryInterval) {
  const Aabb box{{-1, -1, -1}, {1, 1, 1}};
  const std::vector<Triangle> tris = randomSoup(3000, box, 0.05f, 91);
  const KdTree tree(tris);
  std::mt19937 rng(92);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), d(-1.0f, 1.0f);
  int outside = 0, hits = 0;
  for (int i = 0; i < 40000; ++i) {
    const Ray ray{lerp(box, {u(rng), u(rng), u(rng)}), {d(rng), d(rng), d(rng)}};
    const Hit h = tree.intersect(ray, 0.0f, kInf);
    if (!h.valid()) continue;
    ++hits;
    const float below = std::nextafter(h.t, 0.0f), above = std::nextafter(h.t, kInf);
    const Hit near = tree.intersect(ray, 0.0f, below), far = tree.intersect(ray, above, kInf);
    const WatertightRay wr(ray);
    float t = 0, bu, bv;
    const bool alone = intersectWatertight(wr, tris[h.prim], 0.0f, below, t, bu, bv);
    if ((near.valid() && near.t > below) || (far.valid() && far.t < above) || alone) {
      if (++outside <= 5)
        ADD_FAILURE() << "hit at t " << h.t << " (prim " << h.prim << "): [0, " << below
                      << "] gives " << near.t << ", [" << above << ", inf) gives " << far.t
                      << ", the test alone " << (alone ? t : kInf) << ", for "
                      << str(ray, 0.0f, kInf);
    }
  }
  EXPECT_GT(hits, 10000);
  EXPECT_EQ(outside, 0);
}

/// A floor of two triangles with boxes standing on it: each box's bottom face lies in the floor's
/// plane, triangulated differently. Rays from above that reach the plane there hit both at the
/// same exact t, which rounds to floats an ulp or so apart. The tree and brute force report the
/// least float t over all triangles, which the triangle test gives each one alone. Budget: zero
/// disagreements.
TEST(HardCases, ClosestHitOnOverlappingCoplanarFacesIsTheLeastT) {
  std::vector<Triangle> tris = {{{-3, 0, -3}, {3, 0, 3}, {3, 0, -3}},
                                {{-3, 0, -3}, {-3, 0, 3}, {3, 0, 3}}};
  for (int i = 0; i < 6; ++i) {
    const float x0 = -2.5f + 0.9f * float(i), x1 = x0 + 0.7f, z0 = -0.5f - 0.3f * float(i);
    const float z1 = 0.3f, y1 = 0.4f + 0.3f * float(i);
    const Vec3 c[8] = {{x0, 0, z0},  {x1, 0, z0},  {x1, 0, z1},  {x0, 0, z1},
                       {x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}};
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                             {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    for (const auto& f : faces) {
      tris.push_back({c[f[0]], c[f[1]], c[f[2]]});
      tris.push_back({c[f[0]], c[f[2]], c[f[3]]});
    }
  }
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(93);
  std::uniform_real_distribution<float> x(-2.6f, 2.8f), z(-2.2f, 0.4f), y(0.05f, 2.0f),
      d(-0.5f, 0.5f);
  int wrong = 0;
  for (int i = 0; i < 40000; ++i) {
    const Ray ray{{x(rng), y(rng), z(rng)}, {d(rng), -1.0f, d(rng)}};
    float least = kInf;
    const WatertightRay wr(ray);
    for (const Triangle& tri : tris) {
      float t, bu, bv;
      if (intersectWatertight(wr, tri, 1e-4f, kInf, t, bu, bv)) least = std::min(least, t);
    }
    const Hit got = tree.intersect(ray, 1e-4f, kInf), want = reference.intersect(ray, 1e-4f, kInf);
    if ((got.t != least || want.t != least) && ++wrong <= 5)
      ADD_FAILURE() << "least t " << least << ", tree " << got.t << " (prim " << got.prim
                    << "), brute force " << want.t << " (prim " << want.prim << "), for "
                    << str(ray, 1e-4f, kInf);
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace kdt::testing
