// Where the kd-tree's answer to one query differs from the exact one (exact_accelerator.h), and
// whether floating point explains it: every such query is classified, and a test fails on any
// that is not one of
//  - tie: the kd-tree's triangle is touched exactly at the exact first t too (a shared edge or
//    vertex, or coplanar faces), and its float t ordered it first;
//  - near tie: it is touched exactly, behind the exact first hit by no more than the two
//    triangles' t error bounds together;
//  - graze: the triangle one side hits and the other does not is within the watertight test's
//    barycentric error bound of its edge (a silhouette edge), or its t within its t bound of the
//    query's tMin or tMax.
#pragma once

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "exact_accelerator.h"
#include "oracle_check.h"

namespace kdtrace::oracle {

struct Disagreement {
  kdt::Ray ray;
  float tMin, tMax;
  bool shadow;
  std::string what;  ///< the two answers
  std::string why;   ///< the classification; empty when floating point does not explain it
};

/// Whether `prim`, which one side hit and the other did not, lies within the watertight test's
/// bounds of a miss: its exact barycentrics within the barycentric bound of an edge, or its exact
/// t within the t bound of tMin or tMax (or the ray lies in its plane).
inline bool grazes(const kdt::Triangle& tri, const kdt::Ray& ray, float tMin, float tMax) {
  const ExactPlaneHit h = exactPlaneHit(tri, ray);
  if (h.inPlane) return true;
  const kdt::WatertightErrorBounds b =
      kdt::watertightErrorBounds(kdt::WatertightRay(ray), tri, float(CGAL::to_double(h.t)));
  const Q bMin = std::min({h.b0, h.b1, h.b2});
  const bool nearEdge = CGAL::abs(bMin) <= Q(double(b.barycentric));
  const bool nearEnd = CGAL::abs(h.t - Q(double(tMin))) <= Q(double(b.t)) ||
                       (std::isfinite(tMax) && CGAL::abs(h.t - Q(double(tMax))) <= Q(double(b.t)));
  return nearEdge || nearEnd;
}

inline Q tBound(const kdt::Triangle& tri, const kdt::Ray& ray, const Q& t) {
  return Q(double(
      kdt::watertightErrorBounds(kdt::WatertightRay(ray), tri, float(CGAL::to_double(t))).t));
}

/// Why the kd-tree's closest hit `got` differs from the exact choice, or "" if unexplained.
inline std::string explainClosest(const ExactAccelerator& exact, const kdt::Ray& ray, float tMin,
                                  float tMax, const kdt::Hit& got) {
  const std::vector<kdt::Triangle>& tris = exact.triangles();
  const std::optional<ExactChoice> want = exact.choose(ray, tMin, tMax);
  if (!got.valid())
    return grazes(tris[want->prim], ray, tMin, tMax) ? "graze (kd-tree misses)" : "";
  const std::vector<ExactHit> touched = exact.touched(ray, tMin, tMax);
  const auto own = std::find_if(touched.begin(), touched.end(),
                                [&](const ExactHit& h) { return h.prim == got.prim; });
  if (own == touched.end())
    return grazes(tris[got.prim], ray, tMin, tMax) ? "graze (kd-tree hits)" : "";
  if (own->t == want->t) return "tie at the exact first t";
  if (own->t - want->t <=
      tBound(tris[got.prim], ray, own->t) + tBound(tris[want->prim], ray, want->t))
    return "near tie within the t bounds";
  return "";
}

/// Why the kd-tree's any-hit answer differs, or "" if unexplained: every triangle that makes the
/// two answers differ must graze.
inline std::string explainOccluded(const ExactAccelerator& exact, const kdt::KdTree& tree,
                                   const kdt::Ray& ray, float tMin, float tMax) {
  const std::vector<kdt::Triangle>& tris = exact.triangles();
  const kdt::Hit blocker = tree.intersect(ray, tMin, tMax);
  if (blocker.valid())  // the kd-tree is occluded, the exact answer is not
    return grazes(tris[blocker.prim], ray, tMin, tMax) ? "graze (kd-tree blocked)" : "";
  for (const ExactHit& h : exact.touched(ray, tMin, tMax))
    if (!grazes(tris[h.prim], ray, tMin, tMax)) return "";
  return "graze (kd-tree not blocked)";
}

/// Answers with the exact accelerator and records every query on which the kd-tree (built on the
/// same triangles) answers differently. Thread-safe: the renderer's workers share it.
class ComparingAccelerator final : public Accelerator {
 public:
  explicit ComparingAccelerator(std::vector<kdt::Triangle> triangles)
      : exact_(triangles), tree_(std::move(triangles)) {}

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const override {
    const kdt::Hit want = exact_.intersect(ray, tMin, tMax), got = tree_.intersect(ray, tMin, tMax);
    count(false);
    const bool sameFloats = want.t == got.t && want.u == got.u && want.v == got.v;
    if (want.prim != got.prim || (want.valid() && !sameFloats)) {
      std::ostringstream s;
      s << "closest: exact prim " << want.prim << " t " << want.t << ", kd-tree prim " << got.prim
        << " t " << got.t;
      // The same triangle with other floats would mean the two ran different tests: unexplained.
      record({ray, tMin, tMax, false, s.str(),
              want.prim == got.prim ? "" : explainClosest(exact_, ray, tMin, tMax, got)});
    }
    return want;
  }

  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const override {
    const bool want = exact_.occluded(ray, tMin, tMax), got = tree_.occluded(ray, tMin, tMax);
    count(true);
    if (want != got)
      record({ray, tMin, tMax, true, want ? "exact blocked, kd-tree not" : "kd-tree blocked only",
              explainOccluded(exact_, tree_, ray, tMin, tMax)});
    return want;
  }

  std::string name() const override { return "exact, compared with the kd-tree"; }
  double buildSeconds() const override { return 0.0; }
  std::vector<std::pair<std::string, std::string>> statistics() const override { return {}; }

  std::vector<Disagreement> disagreements() const {
    const std::lock_guard lock(mutex_);
    return disagreements_;
  }
  std::size_t closestQueries() const { return closest_; }
  std::size_t shadowQueries() const { return shadow_; }

 private:
  void count(bool shadow) const {
    const std::lock_guard lock(mutex_);
    ++(shadow ? shadow_ : closest_);
  }
  void record(Disagreement d) const {
    const std::lock_guard lock(mutex_);
    disagreements_.push_back(std::move(d));
  }

  ExactAccelerator exact_;
  kdt::KdTree tree_;
  mutable std::mutex mutex_;
  mutable std::vector<Disagreement> disagreements_;
  mutable std::size_t closest_ = 0, shadow_ = 0;
};

inline std::string describe(const Disagreement& d) {
  std::ostringstream s;
  s.precision(9);
  s << (d.shadow ? "shadow " : "") << describe(d.ray) << " t in [" << d.tMin << ", " << d.tMax
    << "]: " << d.what << " -> " << (d.why.empty() ? "UNEXPLAINED" : d.why);
  return s.str();
}

}  // namespace kdtrace::oracle
