// Rays that stress the traversal's arithmetic: parallel to split planes, starting on them, with
// signed zeros, NaN and infinities; and every triangle must be reachable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

int countFailures(const KdTree& tree, const Reference& reference, const Ray& ray, float tMin,
                  float tMax, int& failures) {
  const std::string problem = compare(tree, reference, ray, tMin, tMax);
  if (!problem.empty() && ++failures <= 5) ADD_FAILURE() << problem;
  return failures;
}

/// Origins on the planes the build splits at (vertex coordinates of the lattice), directions
/// along the axes with +0 and -0 in the other components, and directions with one zero
/// component so that the ray runs inside a split plane.
TEST(KdTree, AgreesOnAxisParallelRaysStartingOnSplitPlanes) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> cell(-1, 8);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int failures = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 org{float(cell(rng)), float(cell(rng)), float(cell(rng))};
    const int axis = i % 3;
    Vec3 dir;
    if (i % 2 == 0) {
      dir = {(i & 4) ? -0.0f : 0.0f, (i & 8) ? -0.0f : 0.0f, (i & 16) ? -0.0f : 0.0f};
      dir[axis] = u(rng) < 0 ? -1.0f : 1.0f;
    } else {
      dir = {u(rng), u(rng), u(rng)};
      dir[axis] = (i & 4) ? -0.0f : 0.0f;
    }
    countFailures(tree, reference, {org, dir}, 0.0f, kInf, failures);
    countFailures(tree, reference, {org, dir}, 0.5f, 3.0f, failures);
  }
}

/// Segments that end (or start) within a few ulps of a lattice plane, where the faces lying in the
/// plane are hit: the split-plane distance must not round the cell holding them out of the
/// interval.
TEST(KdTree, AgreesOnSegmentsEndingOnSplitPlanes) {
  const std::vector<Triangle> tris = latticeCubes(4);
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(36);
  std::uniform_real_distribution<float> u(-1.0f, 8.0f), n(-1.0f, 1.0f);
  std::uniform_int_distribution<int> plane(0, 7), ulps(-3, 3);
  int failures = 0;
  for (int i = 0; i < 40000; ++i) {
    const Ray ray{{u(rng), u(rng), u(rng)}, {n(rng), n(rng), n(rng)}};
    const int axis = i % 3;
    const double t = (double(plane(rng)) - ray.org[axis]) / ray.dir[axis];
    if (!(t > 0.0)) continue;
    float tEnd = static_cast<float>(t);
    for (int k = ulps(rng); k != 0; k += (k > 0 ? -1 : 1))
      tEnd = std::nextafter(tEnd, k > 0 ? kInf : 0.0f);
    countFailures(tree, reference, ray, 0.0f, tEnd, failures);
    countFailures(tree, reference, ray, tEnd, kInf, failures);
  }
}

/// Rays aimed at the open edges of separate square tiles, each in an axis-aligned plane with empty
/// space around it, where the tree's planes run through the tiles and along their edges. No other
/// face shares an edge to catch a ray that slips past it (as on a closed mesh). Fails when the
/// plane-distance widening is removed (kWiden = 0); a one-sided node narrowing its far child's
/// interval by tp + e instead of tp − e is not caught by this or any other test (docs/kdtree.md).
TEST(KdTree, AgreesOnRaysAimedAtOpenTileEdges) {
  std::vector<Triangle> tris;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const float x = 2.0f * i, y = 2.0f * j, z = float((i + 2 * j) % 5);
      tris.push_back({{x, y, z}, {x + 1, y, z}, {x + 1, y + 1, z}});
      tris.push_back({{x, y, z}, {x + 1, y + 1, z}, {x, y + 1, z}});
    }
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(38);
  std::uniform_real_distribution<float> u(-1.0f, 12.0f), along(0.0f, 1.0f), height(-3.0f, 8.0f);
  std::uniform_int_distribution<int> tile(0, 5), side(0, 1);
  int failures = 0;
  for (int i = 0; i < 40000; ++i) {
    const int ti = tile(rng), tj = tile(rng);
    Vec3 target{2.0f * ti, 2.0f * tj, float((ti + 2 * tj) % 5)};
    const int edgeAxis = i % 2;  // the tile edge runs along the other of x and y
    target[edgeAxis] += float(side(rng));
    target[1 - edgeAxis] += along(rng);
    const Vec3 org{u(rng), u(rng), height(rng)};
    countFailures(tree, reference, {org, target - org}, 0.0f, kInf, failures);
  }
}

/// As countFailures, except where brute force's hit lies within the test's own error bound
/// (watertightErrorBounds) of tMin: an origin on the triangle's plane, whose exact hit may lie
/// before the segment. The tree, which visits no cell behind the origin, may then rightly give
/// the next hit instead: brute force's over the rest of the segment, beyond that bound.
int countFailuresBeyondStart(const KdTree& tree, const Reference& reference,
                             const std::vector<Triangle>& tris, const Ray& ray, float tMin,
                             float tMax, int& failures) {
  const std::string problem = compare(tree, reference, ray, tMin, tMax);
  if (problem.empty()) return failures;
  const Hit got = tree.intersect(ray, tMin, tMax);
  float start = tMin;
  for (int skipped = 0; skipped < 8; ++skipped) {
    const Hit want = reference.intersect(ray, start, tMax);
    if (!want.valid()) break;
    const float bound = watertightErrorBounds(WatertightRay(ray), tris[want.prim], want.t).t;
    if (!(want.t - tMin <= bound)) break;  // unambiguous: the tree had to find this one
    start = std::nextafter(want.t + bound, kInf);
    const Hit next = reference.intersect(ray, start, tMax);
    if (next.valid() == got.valid() && (!got.valid() || got.t == next.t)) return failures;
  }
  if (++failures <= 5) ADD_FAILURE() << problem;
  return failures;
}

/// Origins a few ulps off the cubes' face planes, which the build cuts empty space at (one-sided
/// nodes), aimed at the cubes' edges and corners, where the planes of nested nodes cross the ray
/// at the same t as the hit: a cell interval narrowed by a rounding error the wrong way loses it.
/// The lattice is scaled by an inexact factor, so that the plane distances round, and centred on
/// 0, so that the ulps around the planes through 0 are subnormal: an origin there aimed at a
/// point in the same plane has a subnormal direction component, whose float reciprocal
/// overflows.
TEST(KdTree, AgreesOnRaysFromJustOffFacePlanesAimedAtCubeEdges) {
  const auto place = [](Vec3 latticePoint) {
    return (latticePoint - Vec3{2.0f, 2.0f, 2.0f}) * 0.37f;
  };
  std::vector<Triangle> tris = latticeCubes(3);
  for (Triangle& t : tris)
    for (Vec3* v : {&t.v0, &t.v1, &t.v2}) *v = place(*v);
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(39);
  std::uniform_int_distribution<int> lattice(0, 5), ulps(-4, 4), axisOf(0, 2);
  std::uniform_real_distribution<float> u(-0.5f, 5.5f), along(0.0f, 1.0f);
  int failures = 0;
  for (int i = 0; i < 40000; ++i) {
    Vec3 target{float(lattice(rng)), float(lattice(rng)), float(lattice(rng))};
    if (i % 2) target[axisOf(rng)] += along(rng);  // on an edge, else at a corner
    Vec3 org{u(rng), u(rng), u(rng)};
    const int planeAxis = axisOf(rng);
    // Half of the origins lie by the plane of the target's face, half by any lattice plane.
    org[planeAxis] = (i % 4 < 2) ? target[planeAxis] : float(lattice(rng));
    org = place(org);
    for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1)
      org[planeAxis] = std::nextafter(org[planeAxis], k > 0 ? kInf : -kInf);
    const Ray ray{org, place(target) - org};
    countFailuresBeyondStart(tree, reference, tris, ray, 0.0f, kInf, failures);
    countFailuresBeyondStart(tree, reference, tris, ray, 0.0f, 1.0f, failures);
  }
}

/// Rays inside the plane of a flat scene and rays grazing the scene's box faces.
TEST(KdTree, AgreesOnRaysInsideTheSceneOfCoplanarTriangles) {
  std::vector<Triangle> tris = randomSoup(200, {{0, 0, 0}, {1, 1, 1}}, 0.1f, 32);
  for (Triangle& t : tris) t.v0.z = t.v1.z = t.v2.z = 0.5f;
  const KdTree tree(tris);
  const Reference reference(tris);
  std::mt19937 rng(33);
  std::uniform_real_distribution<float> u(-0.2f, 1.2f);
  int failures = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 org{u(rng), u(rng), (i % 3 == 0) ? 0.5f : u(rng)};
    Vec3 dir{u(rng) - 0.5f, u(rng) - 0.5f, (i % 3 == 0) ? ((i & 1) ? -0.0f : 0.0f) : u(rng) - 0.5f};
    countFailures(tree, reference, {org, dir}, 0.0f, kInf, failures);
  }
}

TEST(KdTree, SignedZeroDirectionsGiveTheSameAnswer) {
  const std::vector<Triangle> tris = latticeCubes(3);
  const KdTree tree(tris);
  for (int mask = 0; mask < 8; ++mask) {
    const Vec3 dir{(mask & 1) ? -0.0f : 0.0f, 1.0f, (mask & 2) ? -0.0f : 0.0f};
    const Hit h = tree.intersect({{0.5f, -3.0f, 0.5f}, dir}, 0.0f, kInf);
    ASSERT_TRUE(h.valid()) << "mask " << mask;
    EXPECT_EQ(h.t, 3.0f) << "mask " << mask;
  }
}

TEST(KdTree, NonFiniteAndEmptyRaysMiss) {
  const KdTree tree(latticeCubes(3));
  const Vec3 good{0.5f, -3.0f, 0.5f}, up{0.0f, 1.0f, 0.0f};
  const std::vector<Ray> rays = {{{kNaN, 0, 0}, up},   {good, {kNaN, 1, 0}},
                                 {{kInf, 0, 0}, up},   {{-kInf, 0.5f, 0.5f}, {1, 0, 0}},
                                 {good, {0, kInf, 0}}, {good, {kInf, -kInf, kNaN}},
                                 {good, {0, 0, 0}},    {good, {-0.0f, -0.0f, -0.0f}}};
  for (const Ray& r : rays) {
    EXPECT_FALSE(tree.intersect(r, 0.0f, kInf).valid()) << str(r, 0.0f, kInf);
    EXPECT_FALSE(tree.occluded(r, 0.0f, kInf)) << str(r, 0.0f, kInf);
  }
  EXPECT_FALSE(tree.intersect({good, up}, kNaN, kInf).valid());
  EXPECT_FALSE(tree.intersect({good, up}, 0.0f, kNaN).valid());
  EXPECT_FALSE(tree.intersect({good, up}, 5.0f, 1.0f).valid());
  EXPECT_TRUE(tree.intersect({good, up}, 0.0f, kInf).valid());  // the same ray, sane, hits
}

/// A ray aimed at each triangle's centroid, limited to a short interval around it, finds it (or
/// one at the same t).
TEST(KdTree, EveryTriangleCanBeHit) {
  std::vector<Triangle> tris = randomSoup(2000, {{0, 0, 0}, {1, 1, 1}}, 0.05f, 34);
  const std::vector<Triangle> cubes = latticeCubes(3);
  tris.insert(tris.end(), cubes.begin(), cubes.end());
  const KdTree tree(tris);
  std::mt19937 rng(35);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    const Triangle& t = tris[i];
    const Vec3 c = (t.v0 + t.v1 + t.v2) * (1.0f / 3.0f);
    const Vec3 dir{n(rng), n(rng), n(rng)};
    const Ray ray{c - dir * 2.0f, dir};
    const Hit h = tree.intersect(ray, 1.999f, 2.001f);
    ASSERT_TRUE(h.valid()) << "triangle " << i << " not hit by " << str(ray, 1.999f, 2.001f);
    const Hit want = bruteForce(tris, ray, 1.999f, 2.001f);
    EXPECT_TRUE(h.prim == i || h.t == want.t)
        << "triangle " << i << ": " << str(ray, 1.999f, 2.001f);
  }
}

TEST(KdTree, DegenerateTrianglesKeepTheirIdsAndAreNeverHit) {
  std::vector<Triangle> tris = {
      {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}},  // collinear
      {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}},  // a point
      {{0, 0, kNaN}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},  // a duplicate: not degenerate
  };
  const KdTree tree(tris);
  ASSERT_EQ(tree.triangles().size(), 5u);
  EXPECT_TRUE(isDegenerate(tris[0]) && isDegenerate(tris[1]) && isDegenerate(tris[2]));
  EXPECT_FALSE(isDegenerate(tris[3]));
  EXPECT_EQ(tree.stats().indices, 2u);
  const Hit h = tree.intersect({{0.25f, 0.25f, 1.0f}, {0, 0, -1}}, 0.0f, kInf);
  ASSERT_TRUE(h.valid());
  EXPECT_TRUE(h.prim == 3 || h.prim == 4);
  EXPECT_FALSE(tree.intersect({{0.5f, 0.0f, 1.0f}, {0, 0, -1}}, 0.0f, 0.5f).valid());
  EXPECT_FALSE(tree.occluded({{1.5f, 0.0f, 1.0f}, {0, 0, -1}}, 0.0f, kInf));
}

}  // namespace
}  // namespace kdt::testing
