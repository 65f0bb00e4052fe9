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

/// Which rays the integrator leaves untraced (RenderSettings::skipZeroContribution, minWeight).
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

class WhittedIntegrator {
 public:
  /// Keeps references; both must outlive the integrator. maxDepth 0 traces primary rays only.
  WhittedIntegrator(const Scene& scene, const SceneGeometry& geometry, int maxDepth,
                    RaySkipping skipping = {});

  /// Radiance along `ray` (unit direction), which is at recursion depth `depth` (0: primary) and
  /// reaches its pixel with `weight`. Counts the shadow, reflection and refraction rays it spawns
  /// and those it skips; the caller counts `ray` itself. Hits before `tMin` are not counted (a
  /// spawned ray's start, render/ray_offset.h).
  glm::vec3 trace(const kdt::Ray& ray, int depth, RayCounts& counts, const PathWeight& weight = {},
                  float tMin = 0.0f) const;

  /// The shaded colour of a known hit seen along unit direction `dir`.
  glm::vec3 shade(const SurfaceHit& hit, glm::vec3 dir, int depth, RayCounts& counts,
                  const PathWeight& weight = {}) const;

 private:
  glm::vec3 directLight(const SurfaceHit& hit, glm::vec3 n, glm::vec3 toViewer, glm::vec3 kd,
                        RayCounts& counts) const;
  /// Casts the shadow ray from `hit` towards `light` (along `toLight` for a directional one).
  bool unoccluded(const SurfaceHit& hit, const Light& light, glm::vec3 toLight,
                  RayCounts& counts) const;
  glm::vec3 spawn(const SurfaceHit& hit, glm::vec3 dir, int depth, const PathWeight& weight,
                  RayCounts& counts) const;
  /// Whether a secondary ray of this path weight can change the image (or, with a minimum
  /// weight, matters enough).
  bool worthTracing(const PathWeight& weight) const;

  const Scene& scene_;
  const SceneGeometry& geometry_;
  int maxDepth_;
  RaySkipping skipping_;
};

/// Mirror reflection of direction `d` about unit normal `n`.
inline glm::vec3 reflectDirection(glm::vec3 d, glm::vec3 n) {
  return d - 2.0f * glm::dot(d, n) * n;
}

/// Snell refraction of unit direction `d` through unit normal `n` (facing against d) with relative
/// index eta = n_from / n_to. Returns false on total internal reflection.
bool refractDirection(glm::vec3 d, glm::vec3 n, float eta, glm::vec3& out);

}  // namespace kdtrace
