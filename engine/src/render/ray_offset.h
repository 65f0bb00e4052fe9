// Spawning secondary rays off a surface by the hit point's own rounding error, without a global
// epsilon and without anything relative to the scene's extent.
//
// Pharr, Jakob & Humphreys, "Physically Based Rendering" 3rd ed. §3.9 "Managing rounding error"
// (4th ed. §6.8.6): the exact surface point lies in the box p ± e, e = SurfaceHit::pointError
// (γ(7)·Σ|b_i·p_i| per component). The box reaches d = dot(|n|, e) along the unit geometric
// normal n, so p + d·n, each component then rounded one float further away, lies strictly on the
// side the ray leaves to. Component i moves by at most |n_i|·d plus two ulps of itself: the
// offset follows the coordinates' own rounding error, so a scene far from the origin keeps its
// shadows (docs/exactness.md, "Secondary-ray offsets from the hit's error bound").
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

#include "kdtrace/scene_geometry.h"
#include "kdtree/triangle_intersect.h"

namespace kdtrace {

namespace ray_offset_detail {
/// The next float towards +∞ (−∞ when `down`); ±0 step to the smallest subnormal, ±∞ stay.
inline float nextFloat(float v, bool down) {
  if (std::isinf(v)) return v;
  if (v == 0.0f)
    return down ? -std::numeric_limits<float>::denorm_min()
                : std::numeric_limits<float>::denorm_min();
  const std::int32_t bits = std::bit_cast<std::int32_t>(v);
  return std::bit_cast<float>(bits + (((v > 0.0f) != down) ? 1 : -1));
}
}  // namespace ray_offset_detail

/// Moves `p`, whose components are within `pointError` of the exact surface point, off its
/// surface to the side of `towards`: along the unit geometric normal `ng`, or along -ng when
/// `towards` points below the surface. Every component with n_i ≠ 0 is rounded away, so the origin
/// leaves the plane even where the error is exactly zero (a floor at y = 0).
inline glm::vec3 offsetRayOrigin(glm::vec3 p, glm::vec3 pointError, glm::vec3 ng,
                                 glm::vec3 towards) {
  const glm::vec3 n = glm::dot(ng, towards) < 0.0f ? -ng : ng;
  const float d = glm::dot(glm::abs(n), pointError);
  glm::vec3 o = p + d * n;
  for (int i = 0; i < 3; ++i)
    if (n[i] != 0.0f) o[i] = ray_offset_detail::nextFloat(o[i], n[i] < 0.0f);
  return o;
}

inline glm::vec3 offsetRayOrigin(const SurfaceHit& hit, glm::vec3 towards) {
  return offsetRayOrigin(hit.position, hit.pointError, hit.geometricNormal, towards);
}

/// Where a ray spawned from `hit` starts: the offset origin is beyond the exact plane, but the
/// triangle test computes t with its own error (pbrt's bound, kdt::watertightErrorBounds, at
/// t = 0 on the triangle left), which at grazing angles on a large triangle exceeds the origin's
/// distance; hits on or beside the surface left are not counted before that.
inline float spawnedRayTMin(const kdt::Ray& ray, const kdt::Triangle& left) {
  return ray_offset_detail::nextFloat(
      kdt::watertightErrorBounds(kdt::WatertightRay(ray), left, 0.0f).t, false);
}

/// A shadow ray from an offset origin to a point light: org + t·dir, t ∈ [0, tMax].
struct ShadowSegment {
  glm::vec3 dir;
  float tMax;
};

/// dir = light − org, so t = 1 is the light up to one rounding per component. The segment ends
/// short of the light by the reach, along the ray, of the light's error box: half an ulp of each
/// of its coordinates (a light placed on a surface is the nearest float to a point of it) and of
/// each of dir's. The triangle test's own error in t depends on the triangle hit, so it is allowed
/// for per hit (shadowHitBeforeEnd), not here.
inline ShadowSegment shadowSegmentTo(glm::vec3 org, glm::vec3 light) {
  const glm::vec3 dir = light - org;
  const glm::vec3 ad = glm::abs(dir);
  const glm::vec3 endError = kdt::gammaBound(1) * (glm::abs(light) + ad);
  const float back = glm::dot(ad, endError) / glm::dot(dir, dir);
  const float tMax = ray_offset_detail::nextFloat(1.0f - back, true);
  return {dir, tMax > 0.0f ? tMax : 0.0f};
}

/// Whether the closest hit at `t` on `tri` along a shadow segment lies before the segment's end
/// even allowing for the triangle test's error in t (pbrt's bound, kdt::watertightErrorBounds):
/// a surface through the light, whose computed t may land either side of the end, does not
/// shadow it. A hit in the first half of the segment is before the end whatever its bound.
inline bool shadowHitBeforeEnd(const kdt::Ray& ray, const kdt::Triangle& tri, float t, float tMax) {
  if (t < 0.5f * tMax) return true;
  return t + kdt::watertightErrorBounds(kdt::WatertightRay(ray), tri, t).t < tMax;
}

/// Whether the shadow segment org + t·dir, t ∈ [0, tMax], from shadowSegmentTo is blocked.
/// `left` is the triangle the segment leaves (spawnedRayTMin).
inline bool shadowSegmentBlocked(const SceneGeometry& geometry, glm::vec3 org,
                                 const ShadowSegment& s, const kdt::Triangle& left) {
  const kdt::Ray ray{{org.x, org.y, org.z}, {s.dir.x, s.dir.y, s.dir.z}};
  const kdt::Hit h = geometry.accelerator().intersect(ray, spawnedRayTMin(ray, left), 1.0f);
  return h.valid() && shadowHitBeforeEnd(ray, geometry.triangle(h.prim), h.t, s.tMax);
}

}  // namespace kdtrace
