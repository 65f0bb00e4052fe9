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
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <cstdint>
#include <iterator>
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

inline ExactPlaneHit exactPlaneHit(const kdt::Triangle& tri, const kdt::Ray& ray) {
  struct V {
    Q x, y, z;
  };
  auto v = [](kdt::Vec3 p) { return V{Q(double(p.x)), Q(double(p.y)), Q(double(p.z))}; };
  auto sub = [](const V& a, const V& b) -> V { return V{a.x - b.x, a.y - b.y, a.z - b.z}; };
  auto cross = [](const V& a, const V& b) -> V {
    return V{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  auto dot = [](const V& a, const V& b) -> Q { return a.x * b.x + a.y * b.y + a.z * b.z; };
  const V p0 = v(tri.v0), p1 = v(tri.v1), p2 = v(tri.v2), o = v(ray.org), d = v(ray.dir);
  const V n = cross(sub(p1, p0), sub(p2, p0));
  ExactPlaneHit h;
  const Q den = dot(n, d);
  if (den == 0) {
    h.inPlane = true;
    return h;
  }
  h.t = dot(n, sub(p0, o)) / den;
  const V x{o.x + h.t * d.x, o.y + h.t * d.y, o.z + h.t * d.z};
  const Q area = dot(n, n);
  h.b0 = dot(n, cross(sub(p1, x), sub(p2, x))) / area;
  h.b1 = dot(n, cross(sub(p2, x), sub(p0, x))) / area;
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
