#include "render/whitted.h"

#include <cmath>
#include <limits>

#include "render/ray_offset.h"
#include "shading/sky.h"
#include "shading/texture_sampling.h"

namespace kdtrace {
namespace {

kdt::Vec3 toKdt(glm::vec3 v) {
  return {v.x, v.y, v.z};
}

bool anyPositive(glm::vec3 v) {
  return v.x > 0.0f || v.y > 0.0f || v.z > 0.0f;
}

}  // namespace

bool refractDirection(glm::vec3 d, glm::vec3 n, float eta, glm::vec3& out) {
  const float cosI = -glm::dot(n, d);
  const float sin2T = eta * eta * std::max(0.0f, 1.0f - cosI * cosI);
  if (sin2T >= 1.0f) return false;
  const float cosT = std::sqrt(1.0f - sin2T);
  out = glm::normalize(eta * d + (eta * cosI - cosT) * n);
  return true;
}

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const SceneGeometry& geometry,
                                     int maxDepth, RaySkipping skipping)
    : scene_(scene), geometry_(geometry), maxDepth_(maxDepth), skipping_(skipping) {}

glm::vec3 WhittedIntegrator::trace(const kdt::Ray& ray, int depth, RayCounts& counts,
                                   const PathWeight& weight, float tMin) const {
  const kdt::Hit hit =
      geometry_.accelerator().intersect(ray, tMin, std::numeric_limits<float>::infinity());
  if (!hit.valid())
    return skyRadiance(scene_.sky, scene_.background, {ray.dir.x, ray.dir.y, ray.dir.z});
  return shade(geometry_.surface(hit), {ray.dir.x, ray.dir.y, ray.dir.z}, depth, counts, weight);
}

glm::vec3 WhittedIntegrator::shade(const SurfaceHit& hit, glm::vec3 dir, int depth,
                                   RayCounts& counts, const PathWeight& weight) const {
  const Material& m = *hit.material;
  // Shade the side the ray arrives from.
  const glm::vec3 n =
      glm::dot(hit.shadingNormal, dir) > 0.0f ? -hit.shadingNormal : hit.shadingNormal;
  glm::vec3 texture(1.0f);
  if (m.diffuseTexture >= 0)
    texture = sampleBilinear(scene_.textures[std::size_t(m.diffuseTexture)], hit.uv);
  const glm::vec3 kd = m.kd * texture;
  glm::vec3 colour = scene_.ambient * m.ka * texture + directLight(hit, n, -dir, kd, counts);
  if (depth >= maxDepth_) return colour;

  // Interpolated normals can send a reflected or refracted ray to the wrong side of the actual
  // triangle near silhouettes, where it would be trapped inside the object; there the geometric
  // normal decides instead.
  const glm::vec3 ng =
      glm::dot(hit.geometricNormal, dir) > 0.0f ? -hit.geometricNormal : hit.geometricNormal;
  glm::vec3 reflectWeight = m.kr;
  if (anyPositive(m.kt)) {
    // Entering or leaving is a property of the triangle's orientation, not of the interpolated
    // normal: the geometric normal points out of the object.
    const bool entering = glm::dot(dir, hit.geometricNormal) < 0.0f;
    const float eta = entering ? 1.0f / m.ior : m.ior;
    glm::vec3 refracted;
    bool through = refractDirection(dir, n, eta, refracted);
    if (through && glm::dot(refracted, ng) >= 0.0f)
      through = refractDirection(dir, ng, eta, refracted);
    if (through) {
      if (const PathWeight w = weight.times(m.kt); worthTracing(w)) {
        ++counts.refraction;
        colour += m.kt * spawn(hit, refracted, depth, w, counts);
      } else {
        ++counts.skipped.refraction;
      }
    } else {
      reflectWeight += m.kt;  // total internal reflection
    }
  }
  if (anyPositive(reflectWeight)) {
    if (const PathWeight w = weight.times(reflectWeight); worthTracing(w)) {
      ++counts.reflection;
      glm::vec3 reflected = reflectDirection(dir, n);
      if (glm::dot(reflected, ng) <= 0.0f) reflected = reflectDirection(dir, ng);
      colour += reflectWeight * spawn(hit, reflected, depth, w, counts);
    } else {
      ++counts.skipped.reflection;
    }
  }
  return colour;
}

bool WhittedIntegrator::worthTracing(const PathWeight& w) const {
  // A channel whose path has a zero factor gets 0 · (finite radiance) = 0 whatever this ray
  // brings back; with no live channel the ray cannot change the pixel.
  if (skipping_.zeroContribution && !(w.live.x || w.live.y || w.live.z)) return false;
  const float minW = skipping_.minWeight;
  return !(w.product.x < minW && w.product.y < minW && w.product.z < minW);
}

glm::vec3 WhittedIntegrator::spawn(const SurfaceHit& hit, glm::vec3 dir, int depth,
                                   const PathWeight& weight, RayCounts& counts) const {
  const kdt::Ray ray{toKdt(offsetRayOrigin(hit, dir)), toKdt(dir)};
  return trace(ray, depth + 1, counts, weight, spawnedRayTMin(ray, geometry_.triangle(hit.prim)));
}

glm::vec3 WhittedIntegrator::directLight(const SurfaceHit& hit, glm::vec3 n, glm::vec3 toViewer,
                                         glm::vec3 kd, RayCounts& counts) const {
  const Material& m = *hit.material;
  // The geometric side the viewer is on: a light on the other side is blocked by the surface
  // itself, whatever the interpolated normal says.
  const float viewerSide = glm::dot(hit.geometricNormal, toViewer);
  glm::vec3 sum(0.0f);
  for (const Light& light : scene_.lights) {
    glm::vec3 toLight;
    glm::vec3 intensity = light.intensity;
    if (light.type == Light::Type::Point) {
      toLight = light.position - hit.position;
      const float d2 = glm::dot(toLight, toLight);
      if (!(d2 > 0.0f)) continue;
      if (light.inverseSquare) intensity /= d2;
    } else {
      toLight = -light.direction;
    }
    const glm::vec3 l = glm::normalize(toLight);
    const float cosTheta = glm::dot(n, l);
    if (!(cosTheta > 0.0f) || glm::dot(hit.geometricNormal, l) * viewerSide <= 0.0f) continue;
    const glm::vec3 r = reflectDirection(-l, n);
    const float rv = std::max(0.0f, glm::dot(r, toViewer));
    const glm::vec3 term = intensity * (kd * cosTheta + m.ks * std::pow(rv, m.shininess));
    // sum starts at +0 and adds non-negative terms, so it is never -0 and adding an exact zero
    // (k_d = k_s = 0, zero intensity, no highlight on a purely specular surface) leaves it
    // bit-identical: the shadow ray could not change the image. A NaN term is not == 0.
    if (skipping_.zeroContribution && term == glm::vec3(0.0f)) {
      ++counts.skipped.shadow;
      continue;
    }
    if (!unoccluded(hit, light, toLight, counts)) continue;
    sum += term;
  }
  return sum;
}

bool WhittedIntegrator::unoccluded(const SurfaceHit& hit, const Light& light, glm::vec3 toLight,
                                   RayCounts& counts) const {
  ++counts.shadow;
  const glm::vec3 org = offsetRayOrigin(hit, toLight);
  if (light.type != Light::Type::Point) {
    const kdt::Ray ray{toKdt(org), toKdt(toLight)};
    return !geometry_.accelerator().occluded(ray, spawnedRayTMin(ray, geometry_.triangle(hit.prim)),
                                             std::numeric_limits<float>::infinity());
  }
  // From the offset origin to the light, stopping short of it by its error bound and by the
  // closest hit's own t error, hence a closest-hit query (render/ray_offset.h).
  return !shadowSegmentBlocked(geometry_, org, shadowSegmentTo(org, light.position),
                               geometry_.triangle(hit.prim));
}

}  // namespace kdtrace
