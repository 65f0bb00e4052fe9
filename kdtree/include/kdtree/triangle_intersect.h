// Ray/triangle intersection. The default is the watertight test of Woop, Benthin & Wald,
// "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013: the ray is sheared so that it runs along
// +z, and the three 2D edge functions are evaluated identically for both triangles that share an
// edge, so a ray through that edge hits at least one of them. Where an edge function is exactly
// zero it is recomputed in double precision, in which the products of floats are exact (the
// paper's fallback). The paper's guarantee assumes that nothing underflows; where the float test
// may have (a subnormal shear, determinant or z-distance), the whole test is done in double,
// where products of floats never underflow. Möller & Trumbore (1997) is kept for comparison.
#pragma once

#include <cmath>
#include <limits>

#include "kdtree/geometry.h"

namespace kdt {

enum class TriangleTest { Watertight, MollerTrumbore };

/// Per-ray constants of the watertight test: the axis permutation and the shear.
struct WatertightRay {
  Vec3 org, dir;
  int kx = 0, ky = 1, kz = 2;
  float sx = 0, sy = 0, sz = 0;
  /// Whether the float shear lost digits to underflow (or overflow): the ray is then tested in
  /// double against every triangle.
  bool inDouble = false;

  explicit WatertightRay(const Ray& ray) : org(ray.org), dir(ray.dir) {
    // Without branches: on incoherent rays each of these comparisons is a coin toss to the branch
    // predictor (docs/kdtree.md, "The watertight test").
    const float d[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
    const float ax = std::fabs(d[0]), ay = std::fabs(d[1]), az = std::fabs(d[2]);
    const int xy = ax > ay, xz = ax > az, yz = ay > az;
    // The axis of the largest component: x if it beats y and z, else y if it beats z, else z.
    kz = 2 - 2 * (xy & xz) - ((xy ^ 1) & yz);
    kx = kz + 1 - 3 * (kz == 2);
    ky = kx + 1 - 3 * (kx == 2);
    // Keep the winding: a negative z direction flips the sheared frame (swaps kx and ky).
    const int swap = (kx ^ ky) & -static_cast<int>(d[kz] < 0.0f);
    kx ^= swap;
    ky ^= swap;
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0f / d[kz];
    // A shear factor is lost where it underflows (below the smallest normal float, or to 0 from a
    // nonzero component), and sz also where 1/dz overflows.
    const auto lost = [](float s) -> int {
      return !(std::fabs(s) >= std::numeric_limits<float>::min());
    };
    inDouble = ((d[kx] != 0.0f) & lost(sx)) | ((d[ky] != 0.0f) & lost(sy)) | lost(sz) |
               static_cast<int>(std::isinf(sz));
  }
};

namespace detail {
inline bool subnormal(float x) {
  return x != 0.0f && std::fabs(x) < std::numeric_limits<float>::min();
}

/// Whether the triangle lies wholly behind the ray's origin along the sheared z axis, so that a
/// hit on it has t <= 0: given the triangle's z-distances from the origin (vertex minus origin,
/// whose signs are exact) and sz = 1/d_z. A hit's t is a weighted mean of the scaled distances with
/// weights of one sign (the edge functions over their sum), and rounding keeps signs, so t <= 0
/// in float and in double alike. With tMin > 0 that is a miss, found without the double-precision
/// path: it lets every shadow ray off a floor at y = 0, which starts at a subnormal height,
/// skip that path for the floor (docs/kdtree.md, "The watertight test").
inline bool whollyBehind(float za, float zb, float zc, float sz) {
  return sz > 0.0f ? (za <= 0.0f && zb <= 0.0f && zc <= 0.0f)
                   : (za >= 0.0f && zb >= 0.0f && zc >= 0.0f);
}
}  // namespace detail

/// The watertight test carried out in double from the float ray and vertices (see the file's
/// comment for when).
inline bool intersectWatertightInDouble(const WatertightRay& r, const Triangle& tri, float tMin,
                                        float tMax, float& tOut, float& uOut, float& vOut) {
  const double dz = r.dir[r.kz];
  const double sx = r.dir[r.kx] / dz, sy = r.dir[r.ky] / dz, sz = 1.0 / dz;
  double a[3], b[3], c[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = double(tri.v0[k]) - r.org[k];
    b[k] = double(tri.v1[k]) - r.org[k];
    c[k] = double(tri.v2[k]) - r.org[k];
  }
  const double ax = a[r.kx] - sx * a[r.kz], ay = a[r.ky] - sy * a[r.kz];
  const double bx = b[r.kx] - sx * b[r.kz], by = b[r.ky] - sy * b[r.kz];
  const double cx = c[r.kx] - sx * c[r.kz], cy = c[r.ky] - sy * c[r.kz];
  const double u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
  const double det = u + v + w;
  if (!(det != 0.0)) return false;
  const double t = sz * (u * a[r.kz] + v * b[r.kz] + w * c[r.kz]) / det;
  const float tf = static_cast<float>(t);
  if (!(tf >= tMin && tf <= tMax) || std::isinf(tf)) return false;
  tOut = tf;
  uOut = static_cast<float>(v / det);
  vOut = static_cast<float>(w / det);
  return true;
}

/// Watertight test. On a hit within [tMin, tMax] writes t and the barycentrics (u, v) of v1 and v2
/// and returns true. NaN anywhere makes it a miss. Degenerate triangles are never hit.
inline bool intersectWatertight(const WatertightRay& r, const Triangle& tri, float tMin, float tMax,
                                float& tOut, float& uOut, float& vOut) {
  if (r.inDouble) return intersectWatertightInDouble(r, tri, tMin, tMax, tOut, uOut, vOut);
  const Vec3 a = tri.v0 - r.org, b = tri.v1 - r.org, c = tri.v2 - r.org;
  const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];

  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    u = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
    v = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
    w = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
  }
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;

  const float det = u + v + w;
  if (!(det != 0.0f)) return false;  // degenerate, edge-on, or NaN

  const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
  const float t = u * az + v * bz + w * cz;
  // Subnormal values keep few digits: a det so small (a ray all but in the triangle's plane)
  // that 1/det overflows and t·(1/det) is inf or NaN; z-distances that small (an origin within
  // 2^-126 of a vertex along the ray) that t is noise.
  if (std::fabs(det) < std::numeric_limits<float>::min() || detail::subnormal(az) ||
      detail::subnormal(bz) || detail::subnormal(cz)) {
    if (tMin > 0.0f && detail::whollyBehind(a[r.kz], b[r.kz], c[r.kz], r.sz)) return false;
    return intersectWatertightInDouble(r, tri, tMin, tMax, tOut, uOut, vOut);
  }
  // The range is checked on t itself, after the division: Woop et al.'s comparison of t·det with
  // tMax·|det| before it rounds differently from the quotient, so it let through hits whose t lay
  // an ulp outside [tMin, tMax], and a closest hit an ulp farther than another one.
  const float rcpDet = 1.0f / det;
  const float tHit = t * rcpDet;
  if (!(tHit >= tMin && tHit <= tMax)) return false;
  tOut = tHit;
  uOut = v * rcpDet;
  vOut = w * rcpDet;
  return true;
}

/// γ(n) = nε/(1 − nε), ε = 2⁻²⁴: the bound on the relative error of n successive float roundings
/// (Higham; "Physically Based Rendering", 4th ed., §6.8.1).
constexpr float gammaBound(int n) {
  constexpr float eps = std::numeric_limits<float>::epsilon() * 0.5f;
  return (float(n) * eps) / (1.0f - float(n) * eps);
}

/// Conservative error bounds of one hit of the watertight test.
struct WatertightErrorBounds {
  /// Bound on |t − t_exact|, t_exact being where the exact ray meets the exact triangle's plane.
  float t = 0.0f;
  /// Bound on the error of each barycentric coordinate e_i/det: a reported hit may lie outside
  /// the exact triangle by at most this much in barycentric terms (and a miss inside it).
  float barycentric = 0.0f;
};

/// The error bounds of a hit at `t` that the watertight test reported on `tri`: pbrt's derivation
/// for this very test ("Physically Based Rendering", 3rd ed. §3.9.6, 4th ed. §6.8.4: δx, δy, δz
/// of the translated and sheared vertices, δe of the edge functions, then δt), plus γ(3)|t| for
/// the rounding of 1/det and the final product, which pbrt leaves out. A second pass over the
/// vertices, so callers ask for it only for the hit they keep.
inline WatertightErrorBounds watertightErrorBounds(const WatertightRay& r, const Triangle& tri,
                                                   float t) {
  const Vec3 a = tri.v0 - r.org, b = tri.v1 - r.org, c = tri.v2 - r.org;
  const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  const float e0 = cx * by - cy * bx, e1 = ax * cy - ay * cx, e2 = bx * ay - by * ax;
  // std::fmax of magnitudes, written out: GCC compiles std::fmax to a call into libm, eight of
  // them per bound (bench-bunny 400×300, 4 spp, recursion 0.523–0.535 s → 0.512–0.516 s). On
  // values that are never −0 this gives fmax's answer, NaN rules included (a NaN loses to a
  // number).
  const auto max2 = [](float a, float b) { return (b != b || a > b) ? a : b; };
  auto max3 = [&](float x, float y, float z) {
    return max2(std::fabs(x), max2(std::fabs(y), std::fabs(z)));
  };
  const float maxZt = max3(r.sz * a[r.kz], r.sz * b[r.kz], r.sz * c[r.kz]);
  const float maxXt = max3(ax, bx, cx), maxYt = max3(ay, by, cy);
  const float deltaZ = gammaBound(3) * maxZt;
  const float deltaX = gammaBound(5) * (maxXt + maxZt);
  const float deltaY = gammaBound(5) * (maxYt + maxZt);
  const float deltaE = 2.0f * (gammaBound(2) * maxXt * maxYt + deltaY * maxXt + deltaX * maxYt);
  const float maxE = max3(e0, e1, e2);
  const float absDet = std::fabs(e0 + e1 + e2);
  WatertightErrorBounds bounds;
  bounds.t = 3.0f * (gammaBound(3) * maxE * maxZt + deltaE * maxZt + deltaZ * maxE) / absDet +
             gammaBound(3) * std::fabs(t);
  // e_i/det with every e_i off by δe, hence det by 3δe.
  bounds.barycentric = (deltaE + 3.0f * deltaE * maxE / absDet) / absDet + gammaBound(2);
  return bounds;
}

/// pbrt-v4's bound on the error of the hit point p = (1−u−v)·v0 + u·v1 + v·v2 evaluated in float
/// ("Physically Based Rendering", 4th ed. §6.8.5): γ(7)·(|b0·v0| + |b1·v1| + |b2·v2|), per
/// component. Whatever the error in (u, v), the interpolated point is on the triangle's plane up
/// to this bound, so a secondary ray is safe once its origin is moved further than the bound's
/// projection on the normal (docs/exactness.md; the engine's Wächter & Binder offset does that).
inline Vec3 barycentricPointErrorBound(const Triangle& tri, float u, float v) {
  const float w = 1.0f - u - v;
  auto sum = [&](int k) {
    return std::fabs(w * tri.v0[k]) + std::fabs(u * tri.v1[k]) + std::fabs(v * tri.v2[k]);
  };
  return Vec3{sum(0), sum(1), sum(2)} * gammaBound(7);
}

/// Möller–Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 2(1), 1997. Not
/// watertight: a ray through a shared edge can slip between the two triangles.
inline bool intersectMollerTrumbore(const Ray& ray, const Triangle& tri, float tMin, float tMax,
                                    float& tOut, float& uOut, float& vOut) {
  const Vec3 e1 = tri.v1 - tri.v0, e2 = tri.v2 - tri.v0;
  const Vec3 p = cross(ray.dir, e2);
  const float det = dot(e1, p);
  if (!(det != 0.0f)) return false;
  const float inv = 1.0f / det;
  const Vec3 s = ray.org - tri.v0;
  const float u = dot(s, p) * inv;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const Vec3 q = cross(s, e1);
  const float v = dot(ray.dir, q) * inv;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  const float t = dot(e2, q) * inv;
  if (!(t >= tMin && t <= tMax)) return false;
  tOut = t;
  uOut = u;
  vOut = v;
  return true;
}

}  // namespace kdt
