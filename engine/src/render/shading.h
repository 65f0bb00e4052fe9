// The terms of one hit of the Whitted model (render/whitted.h states it), shared by every
// integrator so that they compute the same floats in the same order whatever order they trace
// rays in: the local term, each light's unshadowed term with the shadow ray that decides it, and
// the secondary rays with their weights. A hit's colour is
//   local + Σ_lights (unblocked ? term : 0) + Σ_secondary weight · radiance(ray)
// summed left to right, lights in scene order, the refraction ray before the reflection ray.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"
#include "kdtree/geometry.h"

namespace kdtrace {

/// Which rays an integrator leaves untraced (RenderSettings::skipZeroContribution, minWeight).
struct RaySkipping {
  bool zeroContribution = true;
  float minWeight = 0.0f;
};

/// The weight a ray's radiance gets in its pixel: the product of the k_r / k_t along its path,
/// and per channel whether none of them was exactly zero. A channel with a zero factor adds
/// exactly nothing whatever the ray brings back (radiance is finite and non-negative), which the
/// product alone cannot tell from an underflow.
struct PathWeight {
  glm::vec3 product{1.0f};
  glm::bvec3 live{true};

  PathWeight times(glm::vec3 w) const {
    return {product * w,
            glm::bvec3(live.x && w.x != 0.0f, live.y && w.y != 0.0f, live.z && w.z != 0.0f)};
  }
};

/// What the terms of one hit share.
struct HitShading {
  const SurfaceHit* hit = nullptr;
  glm::vec3 dir{0.0f};    ///< unit direction of the arriving ray
  glm::vec3 n{0.0f};      ///< shading normal on the side the ray arrives from
  glm::vec3 kd{0.0f};     ///< diffuse reflectance, textured
  glm::vec3 local{0.0f};  ///< what needs no ray: the ambient term plus emission
};

HitShading beginShading(const Scene& scene, const SurfaceHit& hit, glm::vec3 dir);

/// When a point light's shadow segment gets its tMin (spawnedRayTMin): at once, or only once the
/// accelerator has found a hit on it (pointLightAnswer). Later saves the bound's divisions on the
/// segments without a hit, most of them: bench-bunny's renders in batches took 0.88× the time. One
/// ray at a time Now is faster, the bound's latency hidden behind the rest of the light term: the
/// recursion took 1.04–1.05× the time with the bound just before its query (docs/performance.md,
/// "Wavefront integrator").
enum class ShadowBound { Now, Later };

/// A shadow ray. Directional lights: any hit in [tMin, tMax = ∞). Point and spot lights: the
/// closest hit in [spawnedRayTMin, tMax = 1] of the segment to the light, which blocks only before
/// the segment's end (render/ray_offset.h, shadowHitBeforeEnd); with ShadowBound::Later their tMin
/// is the least positive float until pointLightAnswer applies the bound.
struct ShadowQuery {
  kdt::Ray ray;
  float tMin = 0.0f, tMax = 0.0f;
  bool boundLater = false;
  bool toPoint = false;
  float segmentEnd = 0.0f;   ///< toPoint: ShadowSegment::tMax
  std::uint32_t leaves = 0;  ///< the triangle the ray leaves
};

/// Light `light`'s term at the hit before shadowing, and the shadow ray that decides whether it
/// is added. False when the light cannot add anything: behind the surface, or (with
/// zero-contribution skipping) a term exactly zero, counted as a skipped shadow ray. A true answer
/// counts the shadow ray.
template <ShadowBound Bound = ShadowBound::Now>
bool lightTerm(const SceneGeometry& geometry, const HitShading& s, const Light& light,
               const RaySkipping& skipping, glm::vec3& term, ShadowQuery& query, RayCounts& counts);

/// The closest hit of a point light's segment `query` from spawnedRayTMin on, given `answer`, the
/// accelerator's closest hit from query.tMin on. With ShadowBound::Later: the same hit if it lies
/// at or beyond the bound (then no hit lies between the two tMins, or it would be the closer), else
/// the segment asked again from the bound; otherwise `answer` itself.
kdt::Hit pointLightAnswer(const SceneGeometry& geometry, const ShadowQuery& query,
                          const kdt::Hit& answer);

/// Whether `query` is blocked, given the accelerator's answer to it: for a point light the closest
/// hit from spawnedRayTMin on (pointLightAnswer), for a directional one any hit (valid() or not).
bool shadowBlockedBy(const SceneGeometry& geometry, const ShadowQuery& query, const kdt::Hit& hit);

/// The same, asking the accelerator for this one ray.
bool shadowBlocked(const SceneGeometry& geometry, const ShadowQuery& query);

/// Whether any material lets shadow rays through (Material::transmissiveShadows with k_t > 0).
/// Without one, every shadow ray stays the one query of shadowBlocked: integrators ask once per
/// scene and pass the answer to shadowTransmittance.
bool shadowsPassThrough(const Scene& scene);

/// The light a shadow ray lets through, per channel: 1 unblocked, 0 blocked. With `passThrough`
/// (shadowsPassThrough), a surface whose material has transmissiveShadows and k_t > 0 does not
/// block: the ray goes on through it, unrefracted (a Whitted-style approximation), its weight
/// multiplied by k_t, so that the answer is the product of the k_t of the surfaces crossed, or 0
/// if it meets any other. `answer` is the accelerator's answer to `query` as for shadowBlockedBy;
/// beyond it, the ray is walked with closest-hit queries.
glm::vec3 shadowTransmittance(const SceneGeometry& geometry, const ShadowQuery& query,
                              const kdt::Hit& answer, bool passThrough);

/// The same for a directional light's any-hit answer `occluded` (Accelerator::occludedAll).
glm::vec3 shadowTransmittanceOccluded(const SceneGeometry& geometry, const ShadowQuery& query,
                                      bool occluded, bool passThrough);

/// The same, asking the accelerator: without `passThrough` exactly shadowBlocked's one query.
glm::vec3 shadowTransmittance(const SceneGeometry& geometry, const ShadowQuery& query,
                              bool passThrough);

/// A reflection or refraction ray of a hit.
struct SecondaryRay {
  kdt::Ray ray;
  float tMin = 0.0f;
  glm::vec3 weight{0.0f};  ///< multiplies the ray's radiance in the hit's colour
  PathWeight path;         ///< the ray's weight in its pixel
};

/// The secondary rays of a hit whose ray arrived with path weight `path`, in the order their
/// radiance is added: the refraction ray, then the reflection ray. Their weights are k_t and k_r,
/// or with Material::fresnel (1 − F)·k_t and F·k_r, F the unpolarised Fresnel reflectance for the
/// material's ior (shading/fresnel.h). On total internal reflection there is no refraction ray
/// and the reflection ray's weight is k_r + k_t (with fresnel: F = 1, k_r). Returns how many (0 to
/// 2); counts them, and the ones it skips.
int secondaryRays(const SceneGeometry& geometry, const HitShading& s, const PathWeight& path,
                  const RaySkipping& skipping, SecondaryRay out[2], RayCounts& counts);

/// Radiance of a ray that leaves the scene along unit direction `dir`.
glm::vec3 missRadiance(const Scene& scene, glm::vec3 dir);

/// Mirror reflection of direction `d` about unit normal `n`.
inline glm::vec3 reflectDirection(glm::vec3 d, glm::vec3 n) {
  return d - 2.0f * glm::dot(d, n) * n;
}

/// Snell refraction of unit direction `d` through unit normal `n` (facing against d) with relative
/// index eta = n_from / n_to. Returns false on total internal reflection.
bool refractDirection(glm::vec3 d, glm::vec3 n, float eta, glm::vec3& out);

}  // namespace kdtrace
