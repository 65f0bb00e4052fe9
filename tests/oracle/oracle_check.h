// The three properties kdtrace's closest hit must have against CGAL's exact answer (issue 5):
//   (1) no leak: where the exact ray touches a triangle, kdtrace hits, and not behind the exact
//       first hit by more than its own t error bound;
//   (2) accuracy: kdtrace's t is within its bound of the exact ray-plane t of the triangle it
//       reports;
//   (3) no false hit: the triangle it reports is touched exactly, or missed by no more than the
//       bound on its barycentric coordinates (kdt::watertightErrorBounds).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>

#include "exact_oracle.h"

namespace kdtrace::oracle {

struct Tally {
  std::size_t rays = 0, exactHits = 0, inPlane = 0, leaks = 0, tErrors = 0, falseHits = 0,
              exactFirst = 0, nearMisses = 0;
  double maxRelError = 0.0, sumRelError = 0.0;
  std::size_t errorSamples = 0;

  std::string summary() const {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%zu rays: %zu exact hits, %zu in a plane (t unchecked), leaks %zu, t beyond "
                  "bound %zu, false hits %zu, near misses within bound %zu, exact first triangle "
                  "%zu; relative t error max %.3g mean %.3g",
                  rays, exactHits, inPlane, leaks, tErrors, falseHits, nearMisses, exactFirst,
                  maxRelError, errorSamples ? sumRelError / double(errorSamples) : 0.0);
    return buf;
  }
};

inline std::string describe(const kdt::Ray& r) {
  std::ostringstream s;
  s.precision(9);
  s << "org (" << r.org.x << ", " << r.org.y << ", " << r.org.z << ") dir (" << r.dir.x << ", "
    << r.dir.y << ", " << r.dir.z << ")";
  return s.str();
}

/// What the watertight test says on every triangle, and on those the oracle found touched: tells a
/// traversal leak (the brute force hits) from one of the triangle test (it does not).
inline std::string bruteForceVerdict(const std::vector<kdt::Triangle>& tris, const kdt::Ray& ray,
                                     const std::vector<ExactHit>& touched) {
  const kdt::WatertightRay wr(ray);
  std::ostringstream s;
  s.precision(9);
  kdt::Hit best;
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    float t, u, v;
    if (!kdt::isDegenerate(tris[i]) && kdt::intersectWatertight(wr, tris[i], 0.0f, best.t, t, u, v))
      best = {t, u, v, i};
  }
  s << "brute-force watertight prim " << best.prim << " t " << best.t << "; touched:";
  for (const ExactHit& h : touched) {
    float t = -1, u = -1, v = -1;
    const bool hit = kdt::intersectWatertight(wr, tris[h.prim], 0.0f, 1e30f, t, u, v);
    s << " " << h.prim << (hit ? " hit" : " missed") << " t " << CGAL::to_double(h.t);
  }
  return s.str();
}

/// Checks kdtrace's answer `got` (from the watertight test) for `ray` on [0, ∞) against the
/// oracle; adds to `tally`; reports the first few failures.
inline void check(const ExactOracle& oracle, const std::vector<kdt::Triangle>& tris,
                  const kdt::Ray& ray, const kdt::Hit& got, Tally& tally) {
  ++tally.rays;
  bool inPlane = false;
  const std::vector<ExactHit> hits = oracle.touched(ray, inPlane);
  const std::optional<ExactHit> first = oracle.first(hits);
  tally.exactHits += first.has_value();
  if (inPlane) {  // t is an interval there; (1) is still checked when the plane is not first
    ++tally.inPlane;
    if (!first || !got.valid()) return;
  }
  auto fail = [&](std::size_t& counter, const std::string& what) {
    if (++counter <= 3)
      ADD_FAILURE() << what << " for " << describe(ray) << " (kdtrace prim " << got.prim << " t "
                    << got.t << ", exact first prim "
                    << (first ? std::to_string(first->prim) : std::string("none")) << " t "
                    << (first ? CGAL::to_double(first->t) : -1.0) << "; "
                    << bruteForceVerdict(tris, ray, hits) << ")";
  };
  if (first && !got.valid()) return fail(tally.leaks, "leak: kdtrace misses");
  if (!got.valid()) return;

  const kdt::WatertightErrorBounds bounds =
      kdt::watertightErrorBounds(kdt::WatertightRay(ray), tris[got.prim], got.t);
  const ExactPlaneHit own = exactPlaneHit(tris[got.prim], ray);
  const Q tGot(double(got.t)), tBound(double(bounds.t));
  if (first && tGot > first->t + tBound) fail(tally.leaks, "leak: kdtrace hits behind");
  if (own.inPlane) return;
  if (CGAL::abs(tGot - own.t) > tBound) fail(tally.tErrors, "t beyond its error bound");
  const Q bMin = std::min({own.b0, own.b1, own.b2});
  if (bMin < 0) {
    if (bMin < -Q(double(bounds.barycentric)))
      fail(tally.falseHits, "false hit beyond the barycentric bound");
    else
      ++tally.nearMisses;
  }
  if (first) {
    const bool same = std::any_of(hits.begin(), hits.end(), [&](const ExactHit& h) {
      return h.prim == got.prim && h.t == first->t;
    });
    tally.exactFirst += same;
    if (own.t != 0) {
      const double rel = CGAL::to_double(CGAL::abs((tGot - first->t) / first->t));
      tally.maxRelError = std::max(tally.maxRelError, rel);
      tally.sumRelError += rel;
      ++tally.errorSamples;
    }
  }
}

}  // namespace kdtrace::oracle
