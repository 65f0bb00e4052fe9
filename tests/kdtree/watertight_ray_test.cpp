// The watertight test's per-ray set-up (Woop, Benthin & Wald 2013, §3): the sheared frame's axes.
// The set-up is written without branches; these tests hold it to the paper's rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "kdtree/triangle_intersect.h"
#include "kdtree_test_support.h"

namespace kdt::testing {
namespace {

/// The rule as the paper states it, with branches: z is the axis of the largest |component|
/// (among equals the first of x, y, z that wins the comparisons below), x and y follow it
/// cyclically, and a negative z component swaps them so that the winding is kept.
void expectedAxes(Vec3 d, int& kx, int& ky, int& kz) {
  const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  kx = kz == 2 ? 0 : kz + 1;
  ky = kx == 2 ? 0 : kx + 1;
  if (d[kz] < 0.0f) std::swap(kx, ky);
}

/// Every direction whose components come from a set with ties, signed zeros, a subnormal, an
/// infinity and NaN: 9^3 of them.
TEST(WatertightRay, AxesFollowThePapersRuleForEveryComponentPattern) {
  const float inf = std::numeric_limits<float>::infinity();
  const float values[] = {
      -2.0f, -1.0f, -0.0f, 0.0f, 1.0f, 2.0f, 1e-40f, inf, std::numeric_limits<float>::quiet_NaN()};
  int failures = 0;
  for (float x : values)
    for (float y : values)
      for (float z : values) {
        const Vec3 d{x, y, z};
        const WatertightRay r(Ray{{0, 0, 0}, d});
        int kx, ky, kz;
        expectedAxes(d, kx, ky, kz);
        if (r.kx == kx && r.ky == ky && r.kz == kz) continue;
        if (++failures <= 5)
          ADD_FAILURE() << "direction " << str(d) << ": axes " << r.kx << r.ky << r.kz
                        << ", expected " << kx << ky << kz;
      }
  EXPECT_EQ(failures, 0);
}

TEST(WatertightRay, ShearUnderflowSendsTheRayToDouble) {
  EXPECT_FALSE(WatertightRay(Ray{{0, 0, 0}, {0.5f, 0.25f, 1.0f}}).inDouble);
  EXPECT_FALSE(WatertightRay(Ray{{0, 0, 0}, {0.0f, 0.0f, 1.0f}}).inDouble);  // zero, not lost
  EXPECT_TRUE(WatertightRay(Ray{{0, 0, 0}, {1e-30f, 0.0f, 1e10f}}).inDouble);
  EXPECT_TRUE(WatertightRay(Ray{{0, 0, 0}, {0.0f, 1e-39f, 1e-39f}}).inDouble);  // 1/d_z overflows
}

}  // namespace
}  // namespace kdt::testing
