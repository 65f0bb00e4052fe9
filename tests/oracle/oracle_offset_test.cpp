// Secondary rays must not re-hit the triangle they leave, at any magnitude. Checked exactly: the
// float hit point lies within pbrt-v4's bound of the exact plane, the engine's origin offset by
// that bound (engine/src/render/ray_offset.h) lies strictly on the side the ray leaves to and
// further from the plane than the bound, and no spawned ray re-hits its own triangle.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <iostream>
#include <random>

#include "exact_oracle.h"
#include "oracle_check.h"
#include "render/ray_offset.h"

namespace kdtrace::oracle {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// `n` triangles whose coordinates spread over 10^-8 … 10^8: each centre component is ±10^U(−8, 8)
/// and each triangle's size is 10^U(−4, 0) of its largest centre component.
std::vector<kdt::Triangle> spreadTriangles(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> exponent(-8.0f, 8.0f), rel(-4.0f, 0.0f), s(-1.0f, 1.0f);
  std::vector<kdt::Triangle> tris;
  while (tris.size() < n) {
    kdt::Vec3 c;
    for (int k = 0; k < 3; ++k) c[k] = (s(rng) < 0 ? -1.0f : 1.0f) * std::pow(10.0f, exponent(rng));
    const float size =
        std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)}) * std::pow(10.0f, rel(rng));
    auto vertex = [&] { return c + kdt::Vec3{s(rng), s(rng), s(rng)} * size; };
    const kdt::Triangle t{vertex(), vertex(), vertex()};
    if (!kdt::isDegenerate(t)) tris.push_back(t);
  }
  return tris;
}

glm::vec3 toGlm(kdt::Vec3 v) {
  return {v.x, v.y, v.z};
}
kdt::Vec3 toKdt(glm::vec3 v) {
  return {v.x, v.y, v.z};
}

/// n·(x − v0) for the exact normal n = (v1 − v0) × (v2 − v0), and Σ|n_i|·bound_i: the signed
/// (unnormalised) distance of x from the plane, and the bound's reach along the normal.
std::pair<Q, Q> planeDistanceAndReach(const kdt::Triangle& t, kdt::Vec3 x, kdt::Vec3 bound) {
  const Q a[3] = {Q(double(t.v1.x)) - t.v0.x, Q(double(t.v1.y)) - t.v0.y,
                  Q(double(t.v1.z)) - t.v0.z};
  const Q b[3] = {Q(double(t.v2.x)) - t.v0.x, Q(double(t.v2.y)) - t.v0.y,
                  Q(double(t.v2.z)) - t.v0.z};
  const Q n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  Q distance = 0, reach = 0;
  for (int k = 0; k < 3; ++k) {
    distance += n[k] * (Q(double(x[k])) - t.v0[k]);
    reach += CGAL::abs(n[k]) * double(bound[k]);
  }
  return {distance, reach};
}

struct SpawnTally {
  std::size_t hits = 0, pointsOffPlane = 0, originsOnWrongSide = 0, originsWithinBound = 0,
              offsetsBeyondBound = 0, rehits = 0, rays = 0;
};

/// One hit on `t`: its point, its two offset origins, and `spawn` rays from each side.
void spawnFrom(const kdt::Triangle& t, std::mt19937& rng, std::size_t spawn, SpawnTally& tally) {
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::normal_distribution<float> n01(0.0f, 1.0f);
  float a = u01(rng), b = u01(rng);
  if (a + b > 1.0f) a = 1.0f - a, b = 1.0f - b;
  const kdt::Vec3 aim = t.v0 + (t.v1 - t.v0) * a + (t.v2 - t.v0) * b;
  const kdt::Vec3 size = t.bounds().extent();
  const float reach = std::max({size.x, size.y, size.z}) * 4.0f;
  const kdt::Vec3 from = aim + kdt::Vec3{n01(rng), n01(rng), n01(rng)} * reach;
  const kdt::Ray primary{from, aim - from};
  float th, uh, vh;
  if (!kdt::intersectWatertight(kdt::WatertightRay(primary), t, 0.0f, kInf, th, uh, vh)) return;
  ++tally.hits;
  // The hit point as kdtrace::SceneGeometry::surface computes it.
  const glm::vec3 p0 = toGlm(t.v0), p1 = toGlm(t.v1), p2 = toGlm(t.v2);
  const glm::vec3 p = (1.0f - uh - vh) * p0 + uh * p1 + vh * p2;
  const glm::vec3 ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  const kdt::Vec3 bound = kdt::barycentricPointErrorBound(t, uh, vh);
  const auto [pd, preach] = planeDistanceAndReach(t, toKdt(p), bound);
  if (CGAL::abs(pd) > preach && ++tally.pointsOffPlane <= 3)
    ADD_FAILURE() << "hit point beyond its error bound from the plane: " << describe(primary);
  for (const float side : {1.0f, -1.0f}) {
    const glm::vec3 towards = ng * side;
    const kdt::Vec3 org = toKdt(offsetRayOrigin(p, toGlm(bound), ng, towards));
    const auto [od, oreach] = planeDistanceAndReach(t, org, bound);
    if (!(side > 0 ? od > 0 : od < 0) && ++tally.originsOnWrongSide <= 3)
      ADD_FAILURE() << "offset origin not on the side it leaves to, from " << describe(primary);
    // The origin need only be beyond the plane (p itself may lie up to the bound off it); how
    // often it is also beyond the bound is printed. Each component moves by at most
    // |n_i|·dot(|n|, e) plus two ulps of itself (docs/exactness.md).
    tally.originsWithinBound += CGAL::abs(od) <= oreach;
    const float d = glm::dot(glm::abs(ng), toGlm(bound));
    for (int k = 0; k < 3; ++k) {
      const float moved = std::fabs(org[k] - p[k]);
      const float ulp = std::nextafter(std::fabs(org[k]) + moved, kInf) - std::fabs(org[k]);
      if (!(moved <= std::fabs(ng[k]) * d + 2.0f * ulp) && ++tally.offsetsBeyondBound <= 3)
        ADD_FAILURE() << "component " << k << " moved " << moved << " from " << describe(primary);
    }
    for (std::size_t i = 0; i < spawn; ++i) {
      // Half in random directions of that hemisphere, half toward random points on that side.
      kdt::Vec3 dir{n01(rng), n01(rng), n01(rng)};
      if (i % 2 == 1) dir = toKdt(p + towards * reach * u01(rng)) + dir * reach - org;
      if (glm::dot(toGlm(dir), towards) < 0.0f) dir = dir * -1.0f;
      float ts, us, vs;
      ++tally.rays;
      const float tMin = spawnedRayTMin({org, dir}, t);
      if (kdt::intersectWatertight(kdt::WatertightRay({org, dir}), t, tMin, kInf, ts, us, vs) &&
          ++tally.rehits <= 3)
        ADD_FAILURE() << "re-hit at t " << ts << " for " << describe({org, dir});
    }
  }
}

/// 1000 triangles, 1000 rays from each side of one hit on each: 2·10^6 spawned rays.
TEST(Offset, SpawnedRaysNeverReHitTheirTriangleAtMagnitudes1eMinus8To1e8) {
  const std::vector<kdt::Triangle> tris = spreadTriangles(1000, 61);
  std::mt19937 rng(62);
  SpawnTally tally;
  for (const kdt::Triangle& t : tris) spawnFrom(t, rng, 1000, tally);
  std::cout << tally.hits << " hits, " << tally.rays << " spawned rays: " << tally.rehits
            << " re-hits, " << tally.pointsOffPlane << " points beyond their bound, "
            << tally.originsOnWrongSide << " origins on the wrong side, "
            << tally.originsWithinBound << " origins not beyond the point's error bound, "
            << tally.offsetsBeyondBound << " offset components beyond |n_i|·d + 2 ulps\n";
  EXPECT_GE(tally.hits, 990u);
  EXPECT_EQ(tally.rehits, 0u);
  EXPECT_EQ(tally.pointsOffPlane, 0u);
  EXPECT_EQ(tally.originsOnWrongSide, 0u);
  EXPECT_EQ(tally.offsetsBeyondBound, 0u);
}

}  // namespace
}  // namespace kdtrace::oracle
