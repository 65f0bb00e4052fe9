// Scenes, rays and the brute-force reference shared by the kd-tree tests. Every generator takes a
// seed, so each failure can be reproduced from the message it prints.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kdtree/kdtree.h"

namespace kdt::testing {

inline std::string str(Vec3 v) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

inline std::string str(const Ray& r, float tMin, float tMax) {
  std::ostringstream s;
  s.precision(9);
  s << "ray org " << str(r.org) << " dir " << str(r.dir) << " t in [" << tMin << ", " << tMax
    << "]";
  return s.str();
}

/// Tests every usable triangle: the answer the tree must reproduce. Which triangles are usable is
/// worked out once, not per ray.
class Reference {
 public:
  explicit Reference(const std::vector<Triangle>& tris) : tris_(tris), usable_(tris.size()) {
    for (std::size_t i = 0; i < tris.size(); ++i) usable_[i] = !isDegenerate(tris[i]);
  }

  Hit intersect(const Ray& ray, float tMin, float tMax,
                TriangleTest test = TriangleTest::Watertight) const {
    Hit hit;
    const bool finiteRay = std::isfinite(ray.org.x) && std::isfinite(ray.org.y) &&
                           std::isfinite(ray.org.z) && std::isfinite(ray.dir.x) &&
                           std::isfinite(ray.dir.y) && std::isfinite(ray.dir.z);
    if (!finiteRay || !(tMin <= tMax)) return hit;
    if (ray.dir.x == 0.0f && ray.dir.y == 0.0f && ray.dir.z == 0.0f) return hit;
    const WatertightRay wr(ray);
    for (std::uint32_t i = 0; i < tris_.size(); ++i) {
      if (!usable_[i]) continue;
      float t, u, v;
      const bool found = test == TriangleTest::Watertight
                             ? intersectWatertight(wr, tris_[i], tMin, tMax, t, u, v)
                             : intersectMollerTrumbore(ray, tris_[i], tMin, tMax, t, u, v);
      // The tree's order of closest hits (geometry.h, hitPrecedes).
      if (found && hitPrecedes(t, i, hit.t, hit.prim)) {
        tMax = t;
        hit = {t, u, v, i};
      }
    }
    return hit;
  }

 private:
  const std::vector<Triangle>& tris_;
  std::vector<bool> usable_;
};

inline Hit bruteForce(const std::vector<Triangle>& tris, const Ray& ray, float tMin, float tMax,
                      TriangleTest test = TriangleTest::Watertight) {
  return Reference(tris).intersect(ray, tMin, tMax, test);
}

/// Empty when the tree's answer agrees with brute force (same t within 1e-6 relative, and the
/// same triangle or one hit at that t); otherwise what differs.
inline std::string compare(const KdTree& tree, const Reference& reference, const Ray& ray,
                           float tMin, float tMax, TriangleTest test = TriangleTest::Watertight) {
  const Hit want = reference.intersect(ray, tMin, tMax, test);
  const Hit got = tree.intersect(ray, tMin, tMax);
  std::ostringstream s;
  s.precision(9);
  if (want.valid() != got.valid()) {
    s << (want.valid() ? "tree misses" : "tree hits") << " (brute force prim " << want.prim << " t "
      << want.t << ", tree prim " << got.prim << " t " << got.t << ") ";
  } else if (want.valid()) {
    const bool sameT = std::fabs(got.t - want.t) <= 1e-6f * std::fabs(want.t) || got.t == want.t;
    if (!sameT) s << "t differs: brute force " << want.t << " tree " << got.t << " ";
    if (got.prim != want.prim) {
      const Hit own = bruteForce({tree.triangles()[got.prim]}, ray, tMin, tMax, test);
      if (!own.valid() || own.t != got.t)
        s << "tree's prim " << got.prim << " is not hit at t " << got.t << " ";
    }
  }
  if (tree.occluded(ray, tMin, tMax) != want.valid()) s << "occluded disagrees ";
  const std::string message = s.str();
  return message.empty() ? message : message + "for " + str(ray, tMin, tMax);
}

inline Vec3 lerp(const Aabb& box, Vec3 f) {
  return {box.lo.x + f.x * (box.hi.x - box.lo.x), box.lo.y + f.y * (box.hi.y - box.lo.y),
          box.lo.z + f.z * (box.hi.z - box.lo.z)};
}

/// Rays for the agreement tests: half aimed at a random point of a random triangle (so that most
/// hit), half with a random direction; origins in a box 1.5 times the scene's; a quarter are
/// segments with a random [tMin, tMax].
class RayGenerator {
 public:
  RayGenerator(const std::vector<Triangle>& tris, const Aabb& bounds, std::uint32_t seed)
      : tris_(tris), rng_(seed) {
    box_ = bounds;
    if (box_.empty()) box_ = {{-1, -1, -1}, {1, 1, 1}};
    const Vec3 e = box_.extent();
    const float pad = std::max({e.x, e.y, e.z, std::fabs(box_.lo.x) * 1e-3f}) * 0.25f;
    box_.lo = box_.lo - Vec3{pad, pad, pad};
    box_.hi = box_.hi + Vec3{pad, pad, pad};
  }

  void next(Ray& ray, float& tMin, float& tMax) {
    ray.org = lerp(box_, {u01(), u01(), u01()});
    if (!tris_.empty() && u01() < 0.5f) {
      const Triangle& t =
          tris_[std::uniform_int_distribution<std::size_t>(0, tris_.size() - 1)(rng_)];
      float a = u01(), b = u01();
      if (a + b > 1) a = 1 - a, b = 1 - b;
      ray.dir = (t.v0 + (t.v1 - t.v0) * a + (t.v2 - t.v0) * b) - ray.org;
    } else {
      ray.dir = {n01(), n01(), n01()};
    }
    tMin = 0.0f;
    tMax = std::numeric_limits<float>::infinity();
    if (u01() < 0.25f) {
      tMin = u01() * 0.5f;
      tMax = tMin + u01() * 2.0f;
    }
  }

  float u01() { return std::uniform_real_distribution<float>(0.0f, 1.0f)(rng_); }
  float n01() { return std::normal_distribution<float>(0.0f, 1.0f)(rng_); }

 private:
  const std::vector<Triangle>& tris_;
  std::mt19937 rng_;
  Aabb box_;
};

/// `n` triangles with random vertices around random centres in `box`, of size up to `size`.
inline std::vector<Triangle> randomSoup(std::size_t n, const Aabb& box, float size,
                                        std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), s(-size, size);
  std::vector<Triangle> tris;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = lerp(box, {u(rng), u(rng), u(rng)});
    const Vec3 e = box.extent();
    auto vertex = [&] { return c + Vec3{s(rng) * e.x, s(rng) * e.y, s(rng) * e.z}; };
    tris.push_back({vertex(), vertex(), vertex()});
  }
  return tris;
}

/// Axis-aligned unit cubes on an integer lattice, two triangles a face: vertices, edges and faces
/// all lie on the planes the build splits at.
inline std::vector<Triangle> latticeCubes(int n) {
  std::vector<Triangle> tris;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        if ((i + j + k) % 2) continue;
        const float x = 2.0f * i, y = 2.0f * j, z = 2.0f * k;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            Vec3 p[4];
            for (int c = 0; c < 4; ++c) {
              Vec3 v{x, y, z};
              v[axis] += float(side);
              v[(axis + 1) % 3] += float(c == 1 || c == 2);
              v[(axis + 2) % 3] += float(c >= 2);
              p[c] = v;
            }
            tris.push_back({p[0], p[1], p[2]});
            tris.push_back({p[0], p[2], p[3]});
          }
      }
  return tris;
}

/// Builds a tree with `config` and checks `rays` random rays against brute force; stops at the
/// fifth failure so that a broken tree does not flood the log. `context` names the build.
inline void expectAgreementOnRandomRays(const std::vector<Triangle>& tris, const Config& config,
                                        std::uint32_t seed, int rays, const std::string& context) {
  const KdTree tree(tris, config);
  const Reference reference(tris);
  RayGenerator generator(tris, tree.bounds(), seed);
  int failures = 0;
  for (int i = 0; i < rays && failures < 5; ++i) {
    Ray ray;
    float tMin, tMax;
    generator.next(ray, tMin, tMax);
    const std::string problem = compare(tree, reference, ray, tMin, tMax, config.triangleTest);
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << "ray " << i << " (seed " << seed << context << "): " << problem;
    }
  }
}

/// `count` queries from RayGenerator.
inline std::vector<RayQuery> generatedQueries(const std::vector<Triangle>& tris, const Aabb& bounds,
                                              std::uint32_t seed, int count) {
  RayGenerator generator(tris, bounds, seed);
  std::vector<RayQuery> queries(count);
  for (RayQuery& q : queries) generator.next(q.ray, q.tMin, q.tMax);
  return queries;
}

/// A pinhole camera's rays through a w × h grid, row by row, so that runs of four neighbours move
/// the same way and form packets (traversal_packet.h): from `eye` towards `target` with a field of
/// view of about 60°, t in [tMin, tMax] in units of |target − eye|.
inline std::vector<RayQuery> cameraQueries(Vec3 eye, Vec3 target, int w, int h, float tMin,
                                           float tMax) {
  const Vec3 forward = target - eye;
  const float length = std::sqrt(dot(forward, forward));
  const Vec3 hint = std::fabs(forward.y) < 0.9f * length ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
  Vec3 right = cross(forward, hint);
  right = right * (length / std::sqrt(dot(right, right)));
  Vec3 up = cross(right, forward);
  up = up * (length / std::sqrt(dot(up, up)));
  std::vector<RayQuery> queries;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float sx = ((float(x) + 0.5f) / float(w) - 0.5f) * 1.15f;
      const float sy = ((float(y) + 0.5f) / float(h) - 0.5f) * 1.15f;
      queries.push_back({{eye, forward + right * sx + up * sy}, tMin, tMax});
    }
  return queries;
}

/// Whether two hits are the same bits (a miss is t = inf, id kNoHit, on both paths).
inline bool sameBits(const Hit& a, const Hit& b) {
  return std::bit_cast<std::uint32_t>(a.t) == std::bit_cast<std::uint32_t>(b.t) &&
         std::bit_cast<std::uint32_t>(a.u) == std::bit_cast<std::uint32_t>(b.u) &&
         std::bit_cast<std::uint32_t>(a.v) == std::bit_cast<std::uint32_t>(b.v) && a.prim == b.prim;
}

/// The tree's stream queries give, bit for bit, the single-ray queries' answers; reports the first
/// five queries that differ. `context` names the scene and seed.
inline void expectStreamMatchesSingleRays(const KdTree& tree, const std::vector<RayQuery>& queries,
                                          const std::string& context) {
  std::vector<Hit> hits(queries.size());
  std::vector<std::uint8_t> occluded(queries.size(), 2);
  tree.intersect(queries, hits);
  tree.occluded(queries, occluded);
  int failures = 0;
  for (std::size_t i = 0; i < queries.size() && failures < 5; ++i) {
    const RayQuery& q = queries[i];
    const Hit want = tree.intersect(q.ray, q.tMin, q.tMax);
    const bool blocked = tree.occluded(q.ray, q.tMin, q.tMax);
    if (sameBits(hits[i], want) && occluded[i] == std::uint8_t(blocked)) continue;
    ++failures;
    ADD_FAILURE() << context << ", query " << i << ": " << str(q.ray, q.tMin, q.tMax)
                  << ": stream prim " << hits[i].prim << " t " << hits[i].t << " u " << hits[i].u
                  << " v " << hits[i].v << ", single prim " << want.prim << " t " << want.t << " u "
                  << want.u << " v " << want.v << "; stream occluded " << int(occluded[i])
                  << ", single " << blocked;
  }
}

}  // namespace kdt::testing
