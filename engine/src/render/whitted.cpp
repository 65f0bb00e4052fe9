#include "render/whitted.h"

#include <limits>

namespace kdtrace {

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const SceneGeometry& geometry,
                                     int maxDepth, RaySkipping skipping)
    : scene_(scene),
      geometry_(geometry),
      maxDepth_(maxDepth),
      skipping_(skipping),
      passThrough_(shadowsPassThrough(scene)) {}

glm::vec3 WhittedIntegrator::trace(const kdt::Ray& ray, int depth, RayCounts& counts,
                                   const PathWeight& weight, float tMin) const {
  const kdt::Hit hit =
      geometry_.accelerator().intersect(ray, tMin, std::numeric_limits<float>::infinity());
  const glm::vec3 dir{ray.dir.x, ray.dir.y, ray.dir.z};
  if (!hit.valid()) return missRadiance(scene_, dir);
  return shade(geometry_.surface(hit), dir, depth, counts, weight);
}

glm::vec3 WhittedIntegrator::shade(const SurfaceHit& hit, glm::vec3 dir, int depth,
                                   RayCounts& counts, const PathWeight& weight) const {
  const HitShading s = beginShading(scene_, hit, dir);
  glm::vec3 colour = s.local + directLight(s, counts);
  if (depth >= maxDepth_) return colour;
  SecondaryRay rays[2];
  const int n = secondaryRays(geometry_, s, weight, skipping_, rays, counts);
  for (int i = 0; i < n; ++i)
    colour += rays[i].weight * trace(rays[i].ray, depth + 1, counts, rays[i].path, rays[i].tMin);
  return colour;
}

glm::vec3 WhittedIntegrator::directLight(const HitShading& s, RayCounts& counts) const {
  glm::vec3 sum(0.0f);
  for (const Light& light : scene_.lights) {
    glm::vec3 term;
    ShadowQuery query;
    if (!lightTerm(geometry_, s, light, skipping_, term, query, counts)) continue;
    const glm::vec3 through = shadowTransmittance(geometry_, query, passThrough_);
    if (through != glm::vec3(0.0f)) sum += term * through;
  }
  return sum;
}

}  // namespace kdtrace
