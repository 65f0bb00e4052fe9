// The exact answer to a ray query, from CGAL. Which triangles a ray touches is decided by the
// exact predicates of Epick (its do_intersect is filtered: interval arithmetic, then exact
// arithmetic when the filter cannot decide) over a CGAL AABB tree; the parameter t of each touched
// triangle is computed in exact rationals (CGAL::Exact_rational) from the float inputs, which
// doubles hold exactly. CGAL's triangles are closed, so a ray through a shared edge touches both
// neighbours. Triangles exactly degenerate, or degenerate to kdt::isDegenerate, are left out on
// both sides.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_integer.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <vector>

#include "kdtree/kdtree.h"

namespace kdtrace::oracle {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// Exact_rational may be a Boost.Multiprecision type with expression templates: helpers that
// return its arithmetic name Q as their return type, so no expression outlives its operands.
using Q = CGAL::Exact_rational;

inline K::Point_3 point(kdt::Vec3 p) {
  return {p.x, p.y, p.z};
}

/// Whether `org` lies strictly on the side the winding's normal (v1−v0)×(v2−v0) points to.
inline bool facesExactly(const kdt::Triangle& t, kdt::Vec3 org) {
  return CGAL::orientation(point(t.v0), point(t.v1), point(t.v2), point(org)) == CGAL::POSITIVE;
}

struct ExactHit {
  std::uint32_t prim = kdt::kNoHit;
  Q t;
};

/// The exact ray-plane parameter and barycentrics of one triangle.
struct ExactPlaneHit {
  bool inPlane = false;  ///< the ray lies in (or parallel to) the triangle's plane
  Q t;
  Q b0, b1, b2;  ///< barycentrics of the ray-plane point; all ≥ 0 iff the triangle is touched
};

namespace exact_detail {
using Z = CGAL::Exact_integer;
struct V {
  Z x, y, z;
};
inline V sub(const V& a, const V& b) {
  return {Z(a.x - b.x), Z(a.y - b.y), Z(a.z - b.z)};
}
inline V scaled(const V& a, const Z& s) {
  return {Z(a.x * s), Z(a.y * s), Z(a.z * s)};
}
inline V cross(const V& a, const V& b) {
  return {Z(a.y * b.z - a.z * b.y), Z(a.z * b.x - a.x * b.z), Z(a.x * b.y - a.y * b.x)};
}
inline Z dot(const V& a, const V& b) {
  return Z(a.x * b.x + a.y * b.y + a.z * b.z);
}

/// The points as integer vectors with one common power of two: every float is m·2^e with an
/// integer m, and scaling all the inputs by the same 2^k changes neither t nor the barycentrics.
inline std::vector<V> integerPoints(std::initializer_list<kdt::Vec3> points) {
  std::vector<std::pair<std::int64_t, int>> parts;  // mantissa, exponent
  int least = std::numeric_limits<int>::max();
  for (const kdt::Vec3& p : points)
    for (int k = 0; k < 3; ++k) {
      int e = 0;
      const double f = std::frexp(double(p[k]), &e);
      parts.push_back({std::int64_t(std::ldexp(f, 53)), e - 53});
      if (f != 0.0) least = std::min(least, e - 53);
    }
  std::vector<V> out;
  for (std::size_t i = 0; i < parts.size(); i += 3) {
    Z c[3];
    for (int k = 0; k < 3; ++k) {
      const auto [m, e] = parts[i + k];
      c[k] = Z(m);
      if (m != 0) c[k] <<= unsigned(e - least);
    }
    out.push_back({c[0], c[1], c[2]});
  }
  return out;
}
}  // namespace exact_detail

/// In integers (no rational normalisation until the three final quotients): with den = n·d,
/// x·den = o·den + d·(n·(p0 − o)) is an integer vector, and so is (p_i − x)·den.
inline ExactPlaneHit exactPlaneHit(const kdt::Triangle& tri, const kdt::Ray& ray) {
  using namespace exact_detail;
  const std::vector<V> v = integerPoints({tri.v0, tri.v1, tri.v2, ray.org, ray.dir});
  const V &p0 = v[0], &p1 = v[1], &p2 = v[2], &o = v[3], &d = v[4];
  const V n = cross(sub(p1, p0), sub(p2, p0));
  ExactPlaneHit h;
  const Z den = dot(n, d);
  if (den == 0) {
    h.inPlane = true;
    return h;
  }
  const Z num = dot(n, sub(p0, o));
  h.t = Q(num) / Q(den);
  const V xd = {Z(o.x * den + d.x * num), Z(o.y * den + d.y * num), Z(o.z * den + d.z * num)};
  const V q0 = sub(scaled(p0, den), xd), q1 = sub(scaled(p1, den), xd),
          q2 = sub(scaled(p2, den), xd);
  const Q area(Z(dot(n, n) * den * den));
  h.b0 = Q(dot(n, cross(q1, q2))) / area;
  h.b1 = Q(dot(n, cross(q2, q0))) / area;
  h.b2 = 1 - h.b0 - h.b1;
  return h;
}

class ExactOracle {
 public:
  explicit ExactOracle(const std::vector<kdt::Triangle>& tris) : tris_(tris) {
    for (std::uint32_t i = 0; i < tris.size(); ++i) {
      const K::Triangle_3 t(point(tris[i].v0), point(tris[i].v1), point(tris[i].v2));
      if (kdt::isDegenerate(tris[i]) || t.is_degenerate()) continue;
      cgal_.push_back(t);
      ids_.push_back(i);
    }
    tree_.insert(cgal_.begin(), cgal_.end());
    tree_.build();
  }

  /// Every touched triangle with t ≥ 0 (rays that lie in a touched triangle's plane are
  /// reported through `inPlane`, since their t is an interval).
  std::vector<ExactHit> touched(const kdt::Ray& ray, bool& inPlane) const {
    inPlane = false;
    std::vector<ExactHit> hits;
    const K::Ray_3 r(point(ray.org), K::Vector_3(ray.dir.x, ray.dir.y, ray.dir.z));
    std::vector<Tree::Primitive_id> found;
    tree_.all_intersected_primitives(r, std::back_inserter(found));
    for (const Tree::Primitive_id& id : found) {
      const std::uint32_t prim = ids_[std::size_t(id - cgal_.begin())];
      const ExactPlaneHit h = exactPlaneHit(tris_[prim], ray);
      if (h.inPlane) {
        inPlane = true;
        continue;
      }
      hits.push_back({prim, h.t});
    }
    return hits;
  }

  /// The exact first hit, or nothing.
  std::optional<ExactHit> first(const std::vector<ExactHit>& hits) const {
    std::optional<ExactHit> best;
    for (const ExactHit& h : hits)
      if (!best || h.t < best->t) best = h;
    return best;
  }

 private:
  using Iterator = std::vector<K::Triangle_3>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  const std::vector<kdt::Triangle>& tris_;
  std::vector<K::Triangle_3> cgal_;
  std::vector<std::uint32_t> ids_;
  Tree tree_;
};

}  // namespace kdtrace::oracle
