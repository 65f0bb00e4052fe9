// Hard cases in the manner of Embree's verify.cpp (NaNTest, InfTest, WatertightTest), each with an
// explicit failure budget: non-finite and signed-zero rays, degenerate triangles, triangles lying
// in split planes, rays inside split planes, and grazing rays over a tessellated plane.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Rays with NaN, +inf or −inf in each of the six components in turn, the other components those
/// of a ray that hits: always a miss. Budget: zero hits, and no crash.
void expectNonFiniteMisses(float bad) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  std::mt19937 rng(81);
  std::uniform_real_distribution<float> u(-1.0f, 8.0f);
  int hits = 0;
  for (int i = 0; i < 6000; ++i) {
    Ray ray{{u(rng), u(rng), u(rng)}, {u(rng) - 3.5f, u(rng) - 3.5f, u(rng) - 3.5f}};
    const int component = i % 6;
    if (component < 3)
      ray.org[component] = bad;
    else
      ray.dir[component - 3] = bad;
    const bool hit = tree.intersect(ray, 0.0f, kInf).valid() || tree.occluded(ray, 0.0f, kInf);
    if (hit && ++hits <= 5) ADD_FAILURE() << "hit: " << str(ray, 0.0f, kInf);
  }
  EXPECT_EQ(hits, 0);
}

TEST(HardCases, NaNTestRayComponentsMiss) {
  expectNonFiniteMisses(kNaN);
}
TEST(HardCases, InfTestPositiveInfinityRayComponentsMiss) {
  expectNonFiniteMisses(kInf);
}
TEST(HardCases, InfTestNegativeInfinityRayComponentsMiss) {
  expectNonFiniteMisses(-kInf);
}

/// −0 instead of +0 in any origin or direction component gives the very same hit. Budget: zero
/// differences.
TEST(HardCases, NegativeZeroComponentsGiveTheSameHit) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  std::mt19937 rng(82);
  std::uniform_int_distribution<int> cell(0, 7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int differences = 0;
  for (int i = 0; i < 4000; ++i) {
    Ray plus{{float(cell(rng)) + 0.5f, float(cell(rng)) + 0.5f, -2.0f}, {u(rng), u(rng), 1.0f}};
    plus.dir[i % 2] = 0.0f;
    if (i % 3 == 0) plus.org[i % 2] = 0.0f;
    Ray minus = plus;
    minus.dir[i % 2] = -0.0f;
    if (i % 3 == 0) minus.org[i % 2] = -0.0f;
    const Hit a = tree.intersect(plus, 0.0f, kInf), b = tree.intersect(minus, 0.0f, kInf);
    if ((a.valid() != b.valid() || a.t != b.t) && ++differences <= 5)
      ADD_FAILURE() << "+0 and -0 differ: " << str(plus, 0.0f, kInf);
  }
  EXPECT_EQ(differences, 0);
}

/// Collinear, point, sliver-underflow, NaN and infinite triangles among good ones: the tree builds,
/// and rays aimed at the degenerate ones' points never report them. Budget: zero hits on them.
TEST(HardCases, DegenerateTrianglesAreNeverHitAndDoNotBreakTheTree) {
  std::vector<Triangle> tris = randomSoup(500, {{0, 0, 0}, {1, 1, 1}}, 0.05f, 83);
  const std::size_t good = tris.size();
  std::mt19937 rng(84);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 500; ++i) {
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
    switch (i % 5) {
      case 0:
        tris.push_back({a, {b.x, a.y, a.z}, {b.y, a.y, a.z}});
        break;  // on a line along x
      case 1:
        tris.push_back({a, a, a});
        break;
      case 2:
        tris.push_back({a, b, b});
        break;
      case 3:
        tris.push_back({a, b, {kNaN, a.y, a.z}});
        break;
      default:
        tris.push_back({a, {kInf, b.y, b.z}, b});
        break;
    }
  }
  const KdTree tree(tris);
  const Reference reference(tris);
  int onDegenerate = 0, disagreements = 0;
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (std::size_t i = good; i < tris.size(); ++i) {
    const Triangle& t = tris[i];
    const Vec3 target = std::isfinite(t.v1.x) ? t.v0 + (t.v1 - t.v0) * 0.25f : t.v0;
    for (int k = 0; k < 8; ++k) {
      const Vec3 dir{n(rng), n(rng), n(rng)};
      const Ray ray{target - dir, dir};
      const Hit h = tree.intersect(ray, 0.0f, kInf);
      if (h.valid() && h.prim >= good && ++onDegenerate <= 5)
        ADD_FAILURE() << "degenerate triangle " << h.prim << " hit by " << str(ray, 0.0f, kInf);
      const std::string problem = compare(tree, reference, ray, 0.0f, kInf);
      if (!problem.empty() && ++disagreements <= 5) ADD_FAILURE() << problem;
    }
  }
  EXPECT_EQ(onDegenerate, 0);
  EXPECT_EQ(disagreements, 0);
}

/// The lattice's faces lie exactly in the planes the build splits at: each face is hit from
/// either side by a ray aimed at its centroid. Budget: zero misses.
TEST(HardCases, TrianglesInASplitPlaneAreHitFromBothSides) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  std::mt19937 rng(85);
  std::uniform_real_distribution<float> u(0.1f, 1.0f);
  int misses = 0;
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    const Triangle& t = tris[i];
    const Vec3 c = (t.v0 + t.v1 + t.v2) * (1.0f / 3.0f);
    const Vec3 n = cross(t.v1 - t.v0, t.v2 - t.v0);
    for (const float side : {1.0f, -1.0f}) {
      const Vec3 dir = n * (-side) + Vec3{u(rng) - 0.55f, u(rng) - 0.55f, u(rng) - 0.55f} * 0.1f;
      const Ray ray{c - dir * 0.5f, dir};
      // Half a unit either side of a face there is no other face: the hit is this one, at 0.5.
      const Hit h = tree.intersect(ray, 0.0f, 0.75f);
      if ((!h.valid() || std::fabs(h.t - 0.5f) > 1e-5f) && ++misses <= 5)
        ADD_FAILURE() << "face " << i << " side " << side << ": " << str(ray, 0.0f, 0.75f);
    }
  }
  EXPECT_EQ(misses, 0);
}

/// Triangles 2^-66 across, seen from 2^30 away: the edge functions and their sum (det) are
/// subnormal in float, so 1/det overflows and t·(1/det) would be inf, while t itself is a normal
/// float. Each is hit at its distance. Budget: zero misses, and t within 1e-6 of 2^30 relative.
TEST(HardCases, TrianglesTooSmallForFloatEdgeFunctionsAreHitAtTheirDistance) {
  const float s = std::ldexp(1.0f, -66), far = std::ldexp(1.0f, 30);
  std::mt19937 rng(87);
  std::uniform_real_distribution<float> u(0.05f, 0.3f);
  int misses = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 corner{float(i % 7) * s, float(i % 5) * s, float(i % 3) * s};
    const std::vector<Triangle> tris = {{corner, corner + Vec3{s, 0, 0}, corner + Vec3{0, s, 0}}};
    const KdTree tree(tris);
    const Ray ray{corner + Vec3{u(rng) * s, u(rng) * s, -far}, {0, 0, 1}};
    for (const float tMax : {kInf, 2.0f * far}) {
      const Hit h = tree.intersect(ray, 0.0f, tMax);
      const bool right = h.valid() && std::fabs(h.t - far) <= 1e-6f * far;
      if ((!right || !tree.occluded(ray, 0.0f, tMax)) && ++misses <= 5)
        ADD_FAILURE() << "t " << h.t << " for " << str(ray, 0.0f, tMax);
    }
  }
  EXPECT_EQ(misses, 0);
}

/// Rays starting on a split plane and running inside it, over triangles lying in that plane
/// (edge-on: never hit) and across cubes standing on it: the tree agrees with brute force.
TEST(HardCases, RaysInsideAndStartingOnSplitPlanesAgreeWithBruteForce) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(86);
  std::uniform_int_distribution<int> plane(0, 7);
  std::uniform_real_distribution<float> u(-1.0f, 8.0f), d(-1.0f, 1.0f);
  int failures = 0;
  for (int i = 0; i < 20000; ++i) {
    const int axis = i % 3;
    Ray ray{{u(rng), u(rng), u(rng)}, {d(rng), d(rng), d(rng)}};
    ray.org[axis] = float(plane(rng));
    if (i % 2 == 0) ray.dir[axis] = 0.0f;  // inside the plane; otherwise leaving it
    const std::string problem = compare(tree, reference, ray, 0.0f, kInf);
    if (!problem.empty() && ++failures <= 5) ADD_FAILURE() << problem;
  }
  EXPECT_EQ(failures, 0);
}

/// A 64 × 64 tessellated square (shared edges everywhere) and rays at 10^-1 … 10^-6 radians to it,
/// aimed at random points of it, many exactly at vertices: every ray hits. Budget: zero misses.
TEST(HardCases, GrazingRaysOnATessellatedPlaneNeverSlipThrough) {
  std::vector<Triangle> tris;
  const int n = 64;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a{float(i), float(j), 0}, b{float(i + 1), float(j), 0},
          c{float(i + 1), float(j + 1), 0}, e{float(i), float(j + 1), 0};
      tris.push_back({a, b, c});
      tris.push_back({a, c, e});
    }
  const KdTree tree(tris);
  std::mt19937 rng(87);
  std::uniform_real_distribution<float> u(1.0f, float(n - 1)), angle(-6.0f, -1.0f), az(0.0f, 6.28f);
  int misses = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 target{u(rng), u(rng), 0.0f};
    if (i % 2 == 0) target = {std::floor(target.x), std::floor(target.y), 0.0f};  // a vertex
    const float slope = std::pow(10.0f, angle(rng)), phi = az(rng);
    const Vec3 dir{std::cos(phi), std::sin(phi), -slope};
    // Start a tenth of the square away, above the plane: dir·t from there lands on the target
    // up to rounding, which may move it by ulps but never off a closed tessellation.
    const Ray ray{target - dir * 0.1f, dir};
    if (!(ray.org.z > 0.0f)) continue;
    if (!tree.intersect(ray, 0.0f, kInf).valid() && ++misses <= 5)
      ADD_FAILURE() << "grazing miss: " << str(ray, 0.0f, kInf);
  }
  EXPECT_EQ(misses, 0);
}

}  // namespace
}  // namespace kdt::testing
