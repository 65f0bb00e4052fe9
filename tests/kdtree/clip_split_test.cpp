// The straddler clip of the build (kdtree/src/clip.h): clipping once to the node's box and cutting
// the polygon by the split plane must give each child the bounds that clipping the triangle to
// that child's box gives.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "clip.h"

namespace kdt::detail {
namespace {

/// Whether a and b differ by at most one float step on every face (both empty counts as equal).
bool withinOneUlp(const Aabb& a, const Aabb& b) {
  if (a.empty() || b.empty()) return a.empty() == b.empty();
  for (int k = 0; k < 3; ++k) {
    if (std::nextafter(a.lo[k], -INFINITY) > b.lo[k] || std::nextafter(a.lo[k], INFINITY) < b.lo[k])
      return false;
    if (std::nextafter(a.hi[k], -INFINITY) > b.hi[k] || std::nextafter(a.hi[k], INFINITY) < b.hi[k])
      return false;
  }
  return true;
}

bool same(const Aabb& a, const Aabb& b) {
  if (a.empty() || b.empty()) return a.empty() == b.empty();
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] != b.lo[k] || a.hi[k] != b.hi[k]) return false;
  return true;
}

TEST(Clip, SplitPartsMatchClippingToEachChild) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> coord(-2.0f, 2.0f), unit(0.0f, 1.0f);
  int exact = 0, trials = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Triangle tri{{coord(rng), coord(rng), coord(rng)},
                       {coord(rng), coord(rng), coord(rng)},
                       {coord(rng), coord(rng), coord(rng)}};
    Aabb box;
    box.extend(Vec3{coord(rng), coord(rng), coord(rng)});
    box.extend(Vec3{coord(rng), coord(rng), coord(rng)});
    const int axis = trial % 3;
    const float pos = box.lo[axis] + unit(rng) * (box.hi[axis] - box.lo[axis]);
    Aabb leftBox = box, rightBox = box;
    leftBox.hi[axis] = pos;
    rightBox.lo[axis] = pos;
    const SplitBounds parts = clipTriangleBoundsSplit(tri, box, axis, pos);
    const Aabb left = clipTriangleBounds(tri, leftBox), right = clipTriangleBounds(tri, rightBox);
    ASSERT_TRUE(withinOneUlp(parts.left, left) && withinOneUlp(parts.right, right))
        << "trial " << trial << ", axis " << axis << ", split at " << pos;
    ++trials;
    exact += same(parts.left, left) && same(parts.right, right);
  }
  // The planes come in another order, so a double may round the other way; the float bounds
  // almost never do.
  EXPECT_GE(exact, trials * 99 / 100) << exact << " of " << trials << " bit-identical";
}

/// The reference: the nearest float, stepped with std::nextafter while on the wrong side of d.
float referenceBelow(double d) {
  float f = static_cast<float>(d);
  while (double(f) > d) f = std::nextafter(f, -INFINITY);
  return f;
}

float referenceAbove(double d) {
  float f = static_cast<float>(d);
  while (double(f) < d) f = std::nextafter(f, INFINITY);
  return f;
}

TEST(Clip, OutwardRoundingGivesTheNearestFloatOnEachSide) {
  std::mt19937_64 rng(22);
  std::vector<double> cases = {0.0,
                               -0.0,
                               1e-300,
                               -1e-300,
                               1e-40,
                               -1e-40,
                               1.0,
                               -1.0,
                               std::nextafter(1.0, 2.0),
                               std::nextafter(-1.0, -2.0),
                               3.0e38,
                               -3.0e38};
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  for (int i = 0; i < 100000; ++i)
    cases.push_back(std::ldexp(mantissa(rng), int(rng() % 200) - 150));
  for (const double d : cases) {
    const float below = floatBelow(d), above = floatAbove(d);
    ASSERT_EQ(std::bit_cast<std::uint32_t>(below), std::bit_cast<std::uint32_t>(referenceBelow(d)))
        << "d = " << d;
    ASSERT_EQ(std::bit_cast<std::uint32_t>(above), std::bit_cast<std::uint32_t>(referenceAbove(d)))
        << "d = " << d;
  }
}

TEST(Clip, SplitPartsOfATriangleOutsideTheBoxAreEmpty) {
  const Triangle tri{{5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  Aabb box;
  box.extend(Vec3{0, 0, 0});
  box.extend(Vec3{1, 1, 1});
  const SplitBounds parts = clipTriangleBoundsSplit(tri, box, 0, 0.5f);
  EXPECT_TRUE(parts.left.empty());
  EXPECT_TRUE(parts.right.empty());
}

}  // namespace
}  // namespace kdt::detail
