// Minimal vector, ray, box and triangle types for the kd-tree. The kd-tree library depends on the
// C++ standard library only, so it carries its own small math instead of GLM.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace kdt {

struct Vec3 {
  float x = 0, y = 0, z = 0;

  constexpr Vec3() = default;
  constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  constexpr float operator[](int axis) const { return axis == 0 ? x : (axis == 1 ? y : z); }
  constexpr float& operator[](int axis) { return axis == 0 ? x : (axis == 1 ? y : z); }
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator*(Vec3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
constexpr Vec3 operator*(float s, Vec3 a) {
  return a * s;
}
constexpr float dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec3 min(Vec3 a, Vec3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline Vec3 max(Vec3 a, Vec3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

/// A ray org + t·dir. dir need not be normalised; t is measured in units of |dir|.
struct Ray {
  Vec3 org;
  Vec3 dir;
};

/// A ray with the interval of t in which hits count, for the queries that take many at once.
struct RayQuery {
  Ray ray;
  float tMin = 0.0f;
  float tMax = 0.0f;
};

/// Axis-aligned box. The default box is empty (lo > hi), so that extending it by a point works.
struct Aabb {
  Vec3 lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
          std::numeric_limits<float>::infinity()};
  Vec3 hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity()};

  void extend(Vec3 p) {
    lo = min(lo, p);
    hi = max(hi, p);
  }
  void extend(const Aabb& b) {
    lo = min(lo, b.lo);
    hi = max(hi, b.hi);
  }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  Vec3 extent() const { return hi - lo; }
  float surfaceArea() const {
    if (empty()) return 0.0f;
    const Vec3 e = extent();
    return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
};

struct Triangle {
  Vec3 v0, v1, v2;

  Aabb bounds() const {
    Aabb b;
    b.extend(v0);
    b.extend(v1);
    b.extend(v2);
    return b;
  }
};

inline constexpr std::uint32_t kNoHit = 0xFFFFFFFFu;

/// The result of a closest-hit query. (u, v) are the barycentric weights of v1 and v2: the hit
/// point is (1-u-v)·v0 + u·v1 + v·v2.
struct Hit {
  float t = std::numeric_limits<float>::infinity();
  float u = 0.0f;
  float v = 0.0f;
  std::uint32_t prim = kNoHit;

  bool valid() const { return prim != kNoHit; }
};

/// The order of closest hits: a hit at t on triangle `id` precedes one at bestT on bestId if its t
/// is less, or equal with a smaller id. A total order, so the closest hit does not depend on the
/// order in which triangles are tested: the kd-tree and a brute-force loop agree even on coplanar
/// overlapping faces (a box standing on a floor), where both are hit at the same float t.
inline bool hitPrecedes(float t, std::uint32_t id, float bestT, std::uint32_t bestId) {
  return t < bestT || (t == bestT && id < bestId);
}

}  // namespace kdt
