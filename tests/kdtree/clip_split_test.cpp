// The straddler clip of the build (kdtree/src/clip.h): clipping once to the node's box and cutting
// the polygon by the split plane must give each child the bounds that clipping the triangle to
// that child's box gives.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
