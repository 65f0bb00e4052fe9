// The Whitted integrator: Turner Whitted, "An Improved Illumination Model for Shaded Display",
// CACM 23(6), 1980. Per channel
//   I = I_a·k_a + Σ_i S_i·I_i·[k_d·max(0, N·L) + k_s·max(0, R·V)^shininess] + k_r·I_r + k_t·I_t
// with Phong's specular term (R = L reflected about N), hard shadows S_i ∈ {0, 1} from one shadow
// ray per light, and recursive mirror reflection and Snell refraction up to a maximum depth.
//
// Simplifications, on purpose: every surface blocks shadow rays, glass included (no caustics or
// coloured shadows); k_r and k_t are constant weights, not Fresnel terms; on total internal
// reflection the transmitted weight k_t is added to the reflected ray.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"
#include "kdtree/geometry.h"

namespace kdtrace {

class WhittedIntegrator {
 public:
  /// Keeps references; both must outlive the integrator. maxDepth 0 traces primary rays only.
  WhittedIntegrator(const Scene& scene, const SceneGeometry& geometry, int maxDepth);

  /// Radiance along `ray` (unit direction), which is at recursion depth `depth` (0: primary).
  /// Counts the shadow, reflection and refraction rays it spawns; the caller counts `ray` itself.
  glm::vec3 trace(const kdt::Ray& ray, int depth, RayCounts& counts) const;

  /// The shaded colour of a known hit seen along unit direction `dir`.
  glm::vec3 shade(const SurfaceHit& hit, glm::vec3 dir, int depth, RayCounts& counts) const;

 private:
  glm::vec3 directLight(const SurfaceHit& hit, glm::vec3 n, glm::vec3 toViewer, glm::vec3 kd,
                        RayCounts& counts) const;
  bool unoccluded(const SurfaceHit& hit, glm::vec3 toLight, float tMax, RayCounts& counts) const;
  glm::vec3 spawn(const SurfaceHit& hit, glm::vec3 dir, int depth, RayCounts& counts) const;

  const Scene& scene_;
  const SceneGeometry& geometry_;
  int maxDepth_;
};

/// Mirror reflection of direction `d` about unit normal `n`.
inline glm::vec3 reflectDirection(glm::vec3 d, glm::vec3 n) {
  return d - 2.0f * glm::dot(d, n) * n;
}

/// Snell refraction of unit direction `d` through unit normal `n` (facing against d) with relative
/// index eta = n_from / n_to. Returns false on total internal reflection.
bool refractDirection(glm::vec3 d, glm::vec3 n, float eta, glm::vec3& out);

}  // namespace kdtrace
