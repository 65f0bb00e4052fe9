// kdt::BoxTree, the top level of instancing: every box a ray crosses is visited, the visits come in
// an order that lets a closest-hit search stop early and still find the closest box, and an
// any-hit search stops at its first answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "kdtree/box_tree.h"

namespace kdt {
namespace {

/// The ray's entry distance into `box` clipped to [tMin, tMax], in double, or NaN if it misses.
double entry(const Ray& ray, const Aabb& box, double tMin, double tMax) {
  for (int a = 0; a < 3; ++a) {
    const double o = ray.org[a], d = ray.dir[a];
    if (d == 0.0) {
      if (o < box.lo[a] || o > box.hi[a]) return std::nan("");
      continue;
    }
    double t0 = (box.lo[a] - o) / d, t1 = (box.hi[a] - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
  }
  return tMin <= tMax ? tMin : std::nan("");
}

std::vector<Aabb> randomBoxes(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> centre(-10.0f, 10.0f), size(0.0f, 1.5f);
  std::vector<Aabb> boxes;
  for (int i = 0; i < n; ++i) {
    const Vec3 c{centre(rng), centre(rng), centre(rng)};
    // One box in ten is flat along an axis: a plane placed by an instance.
    Vec3 h{size(rng), size(rng), size(rng)};
    if (i % 10 == 0) h[i % 3] = 0.0f;
    boxes.push_back({c - h, c + h});
  }
  return boxes;
}

Ray randomRay(std::mt19937& rng) {
  std::uniform_real_distribution<float> p(-12.0f, 12.0f), d(-1.0f, 1.0f);
  Ray ray{{p(rng), p(rng), p(rng)}, {d(rng), d(rng), d(rng)}};
  // Some rays run parallel to a split plane.
  if (rng() % 8 == 0) ray.dir[int(rng() % 3)] = 0.0f;
  return ray;
}

TEST(BoxTree, VisitsEveryBoxTheRayCrosses) {
  std::mt19937 rng(11);
  const std::vector<Aabb> boxes = randomBoxes(rng, 2000);
  const BoxTree tree(boxes);
  EXPECT_GT(tree.nodeCount(), 100u);
  for (int r = 0; r < 3000; ++r) {
    const Ray ray = randomRay(rng);
    const float tMax = (r % 2) ? 1e30f : 8.0f;
    std::set<std::uint32_t> visited;
    tree.traverse(ray, 0.0f, tMax, [&](std::uint32_t id, float t) {
      visited.insert(id);
      return t;
    });
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
      if (!std::isnan(entry(ray, boxes[i], 0.0, tMax))) {
        ASSERT_TRUE(visited.count(i)) << "ray " << r << " misses box " << i << " org (" << ray.org.x
                                      << ", " << ray.org.y << ", " << ray.org.z << ") dir ("
                                      << ray.dir.x << ", " << ray.dir.y << ", " << ray.dir.z << ")";
      }
  }
}

TEST(BoxTree, ClosestSearchStoppingEarlyFindsTheNearestBox) {
  std::mt19937 rng(12);
  const std::vector<Aabb> boxes = randomBoxes(rng, 2000);
  const BoxTree tree(boxes);
  std::size_t visits = 0, found = 0;
  for (int r = 0; r < 3000; ++r) {
    const Ray ray = randomRay(rng);
    double best = std::numeric_limits<double>::infinity();
    for (const Aabb& b : boxes) {
      const double t = entry(ray, b, 0.0, 1e30);
      if (t < best) best = t;
    }
    // "Hitting" a box at its entry distance: the walk must reach the nearest box before it stops.
    double got = std::numeric_limits<double>::infinity();
    tree.traverse(ray, 0.0f, 1e30f, [&](std::uint32_t id, float tMax) {
      ++visits;
      const double t = entry(ray, boxes[id], 0.0, tMax);
      if (t < got) got = t;
      return std::isinf(got) ? tMax : float(got);
    });
    found += std::isfinite(best);
    ASSERT_EQ(std::isfinite(best), std::isfinite(got)) << "ray " << r;
    if (std::isfinite(best)) {
      ASSERT_NEAR(got, best, 1e-5 * (1 + std::fabs(best))) << "ray " << r;
    }
  }
  EXPECT_GT(found, 1000u);
  // Early exit: far fewer visits than boxes crossed in all.
  std::cout << double(visits) / 3000 << " visits per ray over " << boxes.size() << " boxes\n";
  EXPECT_LT(visits, 3000u * 40u);
}

TEST(BoxTree, AnyHitSearchStopsAtItsFirstAnswer) {
  std::mt19937 rng(13);
  const BoxTree tree(randomBoxes(rng, 500));
  for (int r = 0; r < 500; ++r) {
    int visits = 0;
    tree.traverse(randomRay(rng), 0.0f, 1e30f, [&](std::uint32_t, float) {
      ++visits;
      return -std::numeric_limits<float>::infinity();
    });
    ASSERT_LE(visits, 1) << "ray " << r;
  }
}

TEST(BoxTree, EmptyBoxesAndNonFiniteRaysAreNeverVisited) {
  std::vector<Aabb> boxes = {Aabb{}, {{0, 0, 0}, {1, 1, 1}}, Aabb{}};
  const BoxTree tree(boxes);
  std::set<std::uint32_t> visited;
  const auto visit = [&](std::uint32_t id, float t) {
    visited.insert(id);
    return t;
  };
  tree.traverse({{0.5f, 0.5f, -5}, {0, 0, 1}}, 0.0f, 1e30f, visit);
  EXPECT_EQ(visited, std::set<std::uint32_t>{1});
  visited.clear();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tree.traverse({{nan, 0.5f, -5}, {0, 0, 1}}, 0.0f, 1e30f, visit);
  tree.traverse({{0.5f, 0.5f, -5}, {0, nan, 1}}, 0.0f, 1e30f, visit);
  tree.traverse({{0.5f, 0.5f, -5}, {0, 0, 1}}, 2.0f, 1.0f, visit);
  EXPECT_TRUE(visited.empty());
  const BoxTree none(std::vector<Aabb>{});
  none.traverse({{0, 0, 0}, {0, 0, 1}}, 0.0f, 1e30f, visit);
  EXPECT_TRUE(visited.empty());
}

}  // namespace
}  // namespace kdt
