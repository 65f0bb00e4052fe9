// Rays that start a subnormal distance off a plane at coordinate 0: every ray spawned from a floor
// at y = 0 does, since the offset origin is the next float above 0. Their z-distances to the
// plane's vertices underflow, which sends the watertight test to its double-precision path, or
// (a product that rounds to 0) keeps it in float; a triangle wholly behind the origin is a miss
// found before either (detail::whollyBehind). The four-wide test must give the scalar test's
// answers bit for bit, and a triangle found wholly behind must be a miss for the double test too.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "kdtree/triangle_intersect.h"
#include "kdtree_test_support.h"
#include "watertight4.h"

namespace kdt::testing {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kLeast = 0x1p-149f;  // the least subnormal

/// Two triangles covering [-6, 6]² in the plane where coordinate `axis` is 0.
std::array<Triangle, 2> planeAtZero(int axis) {
  const auto point = [axis](float s, float t) {
    Vec3 p{0, 0, 0};
    p[(axis + 1) % 3] = s;
    p[(axis + 2) % 3] = t;
    return p;
  };
  return {Triangle{point(-6, 6), point(6, 6), point(6, -6)},
          Triangle{point(-6, 6), point(6, -6), point(-6, -6)}};
}

struct Answer {
  bool hit = false;
  float t = 0, u = 0, v = 0;
};

Answer scalar(const Ray& ray, const Triangle& tri, float tMin) {
  Answer a;
  a.hit = intersectWatertight(WatertightRay(ray), tri, tMin, kInf, a.t, a.u, a.v);
  return a;
}

Answer inDouble(const Ray& ray, const Triangle& tri, float tMin) {
  Answer a;
  a.hit = intersectWatertightInDouble(WatertightRay(ray), tri, tMin, kInf, a.t, a.u, a.v);
  return a;
}

std::string describe(const Ray& ray, float tMin) {
  return str(ray, tMin, kInf);
}

/// Budget: no disagreement. Rays from heights of 1 to 2^20 least subnormals on either side of the
/// plane, leaving it or heading for it, with the plane's axis the largest direction component or
/// not, and with tMin 0, the least subnormal or 1e-7.
TEST(HardCases, RaysFromASubnormalHeightOffAPlaneAtZeroAgreeInEveryTest) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<float> onPlane(-5.0f, 5.0f), component(-1.0f, 1.0f);
  const float tMins[] = {0.0f, kLeast, 1e-7f};
  const float heights[] = {kLeast, 3 * kLeast, 1000 * kLeast, 0x1p-129f};
  int checked = 0, behind = 0, failures = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const std::array<Triangle, 2> plane = planeAtZero(axis);
    // A triangle in front, at distance 1 from the plane, so that groups hold hits and misses.
    Triangle ahead = plane[0];
    ahead.v0[axis] = ahead.v1[axis] = ahead.v2[axis] = 1.0f;
    for (int i = 0; i < 400; ++i) {
      Ray ray;
      ray.org[(axis + 1) % 3] = onPlane(rng);
      ray.org[(axis + 2) % 3] = onPlane(rng);
      const float side = i % 2 ? 1.0f : -1.0f;
      ray.org[axis] = side * heights[(i / 2) % 4];
      for (int k = 0; k < 3; ++k) ray.dir[k] = component(rng);
      // Along the plane's axis: dominant (shadow rays to a light overhead) or not; leaving the
      // plane or heading for it.
      const float along = (i / 8) % 2 ? 5.0f : 0.3f;
      ray.dir[axis] = ((i / 16) % 2 ? side : -side) * along;
      for (const float tMin : tMins) {
        const Triangle* group[4] = {&plane[0], &ahead, &plane[1], &plane[1]};
        // Where the plane lies wholly behind the origin and tMin > 0, the scalar test reports a
        // miss without the double-precision test; that test must find none either.
        const WatertightRay frame(ray);
        for (const Triangle* tri : {&plane[0], &plane[1]}) {
          const int kz = frame.kz;
          if (!(tMin > 0.0f) ||
              !detail::whollyBehind(tri->v0[kz] - ray.org[kz], tri->v1[kz] - ray.org[kz],
                                    tri->v2[kz] - ray.org[kz], frame.sz))
            continue;
          const Answer s = scalar(ray, *tri, tMin), d = inDouble(ray, *tri, tMin);
          ++behind;
          if (s.hit || d.hit) {
            if (++failures <= 5)
              ADD_FAILURE() << "behind the origin, yet scalar " << s.hit << " t " << s.t
                            << ", double " << d.hit << " t " << d.t << " for "
                            << describe(ray, tMin);
          }
        }
        // Four-wide against the scalar closest of the four.
        detail::Group g;
        for (int k = 0; k < 4; ++k) {
          g.tri[k] = group[k];
          g.id[k] = std::uint32_t(k);
        }
        const WatertightRay wr(ray);
        const detail::LaneHit four = detail::intersectWatertight4<false>(wr, g, tMin, kInf, ~0u);
        int bestLane = -1;
        float bestT = kInf;
        Answer best;
        for (int k = 0; k < 4; ++k) {
          const Answer a = scalar(ray, *group[k], tMin);
          if (a.hit && hitPrecedes(a.t, g.id[k], bestT, bestLane < 0 ? ~0u : g.id[bestLane])) {
            bestLane = k;
            bestT = a.t;
            best = a;
          }
        }
        ++checked;
        if (four.lane != bestLane ||
            (bestLane >= 0 && (four.t != best.t || four.u != best.u || four.v != best.v))) {
          if (++failures <= 5)
            ADD_FAILURE() << "four-wide lane " << four.lane << " t " << four.t << ", scalar lane "
                          << bestLane << " t " << best.t << " for " << describe(ray, tMin);
        }
      }
    }
  }
  EXPECT_EQ(failures, 0) << "of " << checked << " four-wide and " << behind << " behind checks";
  EXPECT_GT(behind, 1000) << "too few rays with the plane behind them to test the shortcut";
}

/// The case the shortcut is for: a ray leaving the plane from just above it never hits the plane
/// with tMin > 0, whether the plane's axis is the largest direction component or not.
TEST(HardCases, RaysLeavingAPlaneAtZeroFromTheLeastHeightMissIt) {
  for (int axis = 0; axis < 3; ++axis) {
    const std::array<Triangle, 2> plane = planeAtZero(axis);
    for (const float along : {5.0f, 0.5f, 0.01f}) {
      Ray ray;
      ray.org[(axis + 1) % 3] = 1.25f;
      ray.org[(axis + 2) % 3] = -2.5f;
      ray.org[axis] = kLeast;
      ray.dir[(axis + 1) % 3] = 0.3f;
      ray.dir[(axis + 2) % 3] = 0.2f;
      ray.dir[axis] = along;
      for (const Triangle& tri : plane)
        EXPECT_FALSE(scalar(ray, tri, kLeast).hit) << describe(ray, kLeast);
    }
  }
}

}  // namespace
}  // namespace kdt::testing
