// The Whitted integrator: Turner Whitted, "An Improved Illumination Model for Shaded Display",
// CACM 23(6), 1980. Per channel
//   I = I_a·k_a + Σ_i S_i·I_i·[k_d·max(0, N·L) + k_s·max(0, R·V)^shininess] + k_r·I_r + k_t·I_t
// with Phong's specular term (R = L reflected about N), hard shadows S_i ∈ {0, 1} from one shadow
// ray per light, and recursive mirror reflection and Snell refraction up to a maximum depth; plus
// the material's emission k_e, which is seen but lights nothing (only lights do). The terms of one
// hit are in render/shading.h; this integrator traces the rays they ask for depth first, one
// accelerator query per ray.
//
// Simplifications, on purpose: every surface blocks shadow rays, glass included, unless its
// material has transmissive_shadows, when the shadow ray goes through it unrefracted with weight
// k_t (a tinted shadow, no caustics); k_r and k_t are constant weights unless the material has
// fresnel (render/shading.h, secondaryRays); on total internal reflection the transmitted weight
// k_t is added to the reflected ray (with fresnel, F = 1 weights it k_r).
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"
#include "kdtree/geometry.h"
#include "render/shading.h"

namespace kdtrace {

class WhittedIntegrator {
 public:
  /// Keeps references; both must outlive the integrator. maxDepth 0 traces primary rays only.
  WhittedIntegrator(const Scene& scene, const SceneGeometry& geometry, int maxDepth,
                    RaySkipping skipping = {});

  /// Radiance along `ray` (unit direction, in the geometry's coordinates: SceneGeometry::toLocal),
  /// which is at recursion depth `depth` (0: primary) and reaches its pixel with `weight`. Counts
  /// the shadow, reflection and refraction rays it spawns and those it skips; the caller counts
  /// `ray` itself. Hits before `tMin` are not counted (a spawned ray's start, render/ray_offset.h).
  glm::vec3 trace(const kdt::Ray& ray, int depth, RayCounts& counts, const PathWeight& weight = {},
                  float tMin = 0.0f) const;

  /// The shaded colour of a known hit seen along unit direction `dir`.
  glm::vec3 shade(const SurfaceHit& hit, glm::vec3 dir, int depth, RayCounts& counts,
                  const PathWeight& weight = {}) const;

 private:
  glm::vec3 directLight(const HitShading& s, RayCounts& counts) const;

  const Scene& scene_;
  const SceneGeometry& geometry_;
  int maxDepth_;
  RaySkipping skipping_;
  bool passThrough_;  ///< shadowsPassThrough(scene_)
};

}  // namespace kdtrace
