// An Accelerator whose answers are decided by CGAL exact predicates (exact_oracle.h): the
// reference the kd-tree's render is compared with (exact_render_test.cpp).
//  - intersect: among the triangles the ray touches exactly with exact t in [tMin, tMax], the
//    least exact t, and at equal t the least id (the kd-tree's order of closest hits).
//  - occluded: whether any triangle is touched exactly with exact t in [tMin, tMax].
// A ray lying in a triangle's plane does not hit it (as in the watertight test, whose det is 0).
// The reported t, u, v are the watertight test's floats on the exactly chosen triangle where that
// test hits it, so that where the decisions agree, the two renders do the same shading arithmetic
// and must match bit for bit; elsewhere they are the exact values rounded.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exact_oracle.h"
#include "kdtrace/accelerator.h"

namespace kdtrace::oracle {

/// The exact closest hit on [tMin, tMax]: the triangle and its exact t.
struct ExactChoice {
  std::uint32_t prim = kdt::kNoHit;
  Q t;
};

class ExactAccelerator final : public Accelerator {
 public:
  explicit ExactAccelerator(std::vector<kdt::Triangle> triangles)
      : tris_(std::move(triangles)), oracle_(tris_) {}

  const std::vector<kdt::Triangle>& triangles() const { return tris_; }

  /// Every triangle touched exactly with t in [tMin, tMax] (tMax may be +inf).
  std::vector<ExactHit> touched(const kdt::Ray& ray, float tMin, float tMax) const {
    if (!usable(ray) || !(tMin <= tMax)) return {};
    bool inPlane = false;
    std::vector<ExactHit> hits = oracle_.touched(ray, inPlane);
    std::erase_if(hits, [&](const ExactHit& h) {
      return h.t < Q(double(tMin)) || (std::isfinite(tMax) && h.t > Q(double(tMax)));
    });
    return hits;
  }

  std::optional<ExactChoice> choose(const kdt::Ray& ray, float tMin, float tMax) const {
    std::optional<ExactChoice> best;
    for (const ExactHit& h : touched(ray, tMin, tMax))
      if (!best || h.t < best->t || (h.t == best->t && h.prim < best->prim))
        best = ExactChoice{h.prim, h.t};
    return best;
  }

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const override {
    const std::optional<ExactChoice> best = choose(ray, tMin, tMax);
    if (!best) return {};
    float t, u, v;
    if (kdt::intersectWatertight(kdt::WatertightRay(ray), tris_[best->prim], tMin, tMax, t, u, v))
      return {t, u, v, best->prim};
    const ExactPlaneHit h = exactPlaneHit(tris_[best->prim], ray);
    return {float(CGAL::to_double(h.t)), float(CGAL::to_double(h.b1)), float(CGAL::to_double(h.b2)),
            best->prim};
  }

  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const override {
    return !touched(ray, tMin, tMax).empty();
  }

  std::string name() const override { return "exact (CGAL)"; }
  double buildSeconds() const override { return 0.0; }
  std::vector<std::pair<std::string, std::string>> statistics() const override {
    return {{"triangles", std::to_string(tris_.size())}};
  }

 private:
  /// CGAL's ray needs finite input and a direction; the renderer's rays have both.
  static bool usable(const kdt::Ray& r) {
    const float c[6] = {r.org.x, r.org.y, r.org.z, r.dir.x, r.dir.y, r.dir.z};
    for (float x : c)
      if (!std::isfinite(x)) return false;
    return r.dir.x != 0.0f || r.dir.y != 0.0f || r.dir.z != 0.0f;
  }

  std::vector<kdt::Triangle> tris_;
  ExactOracle oracle_;
};

}  // namespace kdtrace::oracle
