#include "render/shading.h"

#include <cmath>
#include <limits>

#include "geometry/vector_helpers.h"
#include "kdtrace/spot_cone.h"
#include "render/ray_offset.h"
#include "shading/fresnel.h"
#include "shading/sky.h"
#include "shading/texture_sampling.h"

namespace kdtrace {
namespace {

bool anyPositive(glm::vec3 v) {
  return v.x > 0.0f || v.y > 0.0f || v.z > 0.0f;
}

/// Whether a secondary ray of this path weight can change the image (or, with a minimum weight,
/// matters enough).
bool worthTracing(const PathWeight& w, const RaySkipping& skipping) {
  // A channel whose path has a zero factor gets 0 · (finite radiance) = 0 whatever this ray
  // brings back; with no live channel the ray cannot change the pixel.
  if (skipping.zeroContribution && !(w.live.x || w.live.y || w.live.z)) return false;
  const float minW = skipping.minWeight;
  return !(w.product.x < minW && w.product.y < minW && w.product.z < minW);
}

SecondaryRay spawned(const SceneGeometry& geometry, const HitShading& s, glm::vec3 dir,
                     glm::vec3 weight, const PathWeight& path) {
  const kdt::Ray ray{toKdt(offsetRayOrigin(*s.hit, dir)), toKdt(dir)};
  return {ray, spawnedRayTMin(ray, geometry.triangle(s.hit->prim)), weight, path};
}

/// The transmittance of `query` from its closest hit `h` on: the product of the k_t of the
/// surfaces that let shadow rays through, met in order along the ray, or 0 at the first that does
/// not. The ray is not refracted (docs/scene-format.md, "Light through glass").
glm::vec3 throughSurfaces(const SceneGeometry& geometry, const ShadowQuery& query, kdt::Hit h) {
  glm::vec3 w(1.0f);
  while (shadowBlockedBy(geometry, query, h)) {
    const Material& m = *geometry.surface(h).material;
    if (!(m.transmissiveShadows && anyPositive(m.kt))) return glm::vec3(0.0f);
    w *= m.kt;
    if (!anyPositive(w)) return glm::vec3(0.0f);
    // On beyond this hit by its own error in t, so that the surface is not met twice.
    const float tBound =
        kdt::watertightErrorBounds(kdt::WatertightRay(query.ray), geometry.triangle(h.prim), h.t).t;
    h = geometry.accelerator().intersect(
        query.ray, ray_offset_detail::nextFloat(h.t + tBound, false), query.tMax);
  }
  return w;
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

HitShading beginShading(const Scene& scene, const SurfaceHit& hit, glm::vec3 dir) {
  const Material& m = *hit.material;
  HitShading s;
  s.hit = &hit;
  s.dir = dir;
  // Shade the side the ray arrives from. A normal map may bend the normal away from a viewer it
  // faces, so with one the triangle's side decides (docs/scene-format.md, "Normal maps").
  const glm::vec3 side = m.normalTexture >= 0 ? hit.geometricNormal : hit.shadingNormal;
  s.n = glm::dot(side, dir) > 0.0f ? -hit.shadingNormal : hit.shadingNormal;
  glm::vec3 texture(1.0f);
  if (m.diffuseTexture >= 0)
    texture = sampleBilinear(scene.textures[std::size_t(m.diffuseTexture)],
                             transformUv(m.diffuseUvTransform, hit.uv));
  s.kd = m.kd * texture;
  s.local = scene.ambient * m.ka * texture;
  // Emission is seen (here, and so in mirrors and through glass) but lights nothing: in Whitted's
  // model only the lights cast light. Skipped when zero, which keeps other images bit-identical.
  if (m.ke != glm::vec3(0.0f)) {
    glm::vec3 emitted = m.ke;
    if (m.emissiveTexture >= 0)
      emitted *= sampleBilinear(scene.textures[std::size_t(m.emissiveTexture)],
                                transformUv(m.emissiveUvTransform, hit.uv));
    s.local += emitted;
  }
  return s;
}

template <ShadowBound Bound>
bool lightTerm(const SceneGeometry& geometry, const HitShading& s, const Light& light,
               const RaySkipping& skipping, glm::vec3& term, ShadowQuery& query,
               RayCounts& counts) {
  const SurfaceHit& hit = *s.hit;
  const Material& m = *hit.material;
  const glm::vec3 toViewer = -s.dir;
  glm::vec3 toLight;
  glm::vec3 intensity = light.intensity;
  // Positions are the geometry's (scene-local, SceneGeometry::origin), the light's too.
  const glm::vec3 lightPosition = geometry.toLocal(light.position);
  const bool directional = light.type == Light::Type::Directional;
  if (!directional) {
    toLight = lightPosition - hit.position;
    const float d2 = glm::dot(toLight, toLight);
    if (!(d2 > 0.0f)) return false;
    if (light.inverseSquare) intensity /= d2;
  } else {
    toLight = -light.direction;
  }
  const glm::vec3 l = glm::normalize(toLight);
  // The preview multiplies in the same order (ui/gl/phong_shader.h).
  if (light.type == Light::Type::Spot)
    intensity *= spotAttenuation(spotCone(light), glm::dot(glm::normalize(light.direction), -l));
  const float cosTheta = glm::dot(s.n, l);
  // The geometric side the viewer is on: a light on the other side is blocked by the surface
  // itself, whatever the interpolated normal says.
  const float viewerSide = glm::dot(hit.geometricNormal, toViewer);
  if (!(cosTheta > 0.0f) || glm::dot(hit.geometricNormal, l) * viewerSide <= 0.0f) return false;
  const glm::vec3 r = reflectDirection(-l, s.n);
  const float rv = std::max(0.0f, glm::dot(r, toViewer));
  term = intensity * (s.kd * cosTheta + m.ks * std::pow(rv, m.shininess));
  // The sum of light terms starts at +0 and adds non-negative terms, so it is never -0 and adding
  // an exact zero (k_d = k_s = 0, zero intensity, no highlight on a purely specular surface) leaves
  // it bit-identical: the shadow ray could not change the image. A NaN term is not == 0.
  if (skipping.zeroContribution && term == glm::vec3(0.0f)) {
    ++counts.skipped.shadow;
    return false;
  }
  ++counts.shadow;
  const glm::vec3 org = offsetRayOrigin(hit, toLight);
  query.leaves = hit.prim;
  if (directional) {
    query.ray = {toKdt(org), toKdt(toLight)};
    query.tMin = spawnedRayTMin(query.ray, geometry.triangle(hit.prim));
    query.tMax = std::numeric_limits<float>::infinity();
    query.toPoint = false;
    return true;
  }
  // From the offset origin to the light (a spot light's too), stopping short of it by its error
  // bound and by the closest hit's own t error, hence a closest-hit query (render/ray_offset.h).
  const ShadowSegment seg = shadowSegmentTo(org, lightPosition);
  query.ray = {toKdt(org), toKdt(seg.dir)};
  query.boundLater = Bound == ShadowBound::Later;
  if constexpr (Bound == ShadowBound::Later)
    query.tMin = std::numeric_limits<float>::denorm_min();
  else
    query.tMin = spawnedRayTMin(query.ray, geometry.triangle(hit.prim));
  query.tMax = 1.0f;
  query.toPoint = true;
  query.segmentEnd = seg.tMax;
  return true;
}

template bool lightTerm<ShadowBound::Now>(const SceneGeometry&, const HitShading&, const Light&,
                                          const RaySkipping&, glm::vec3&, ShadowQuery&, RayCounts&);
template bool lightTerm<ShadowBound::Later>(const SceneGeometry&, const HitShading&, const Light&,
                                            const RaySkipping&, glm::vec3&, ShadowQuery&,
                                            RayCounts&);

kdt::Hit pointLightAnswer(const SceneGeometry& geometry, const ShadowQuery& query,
                          const kdt::Hit& answer) {
  if (!query.boundLater || !answer.valid()) return answer;
  const float tMin = spawnedRayTMin(query.ray, geometry.triangle(query.leaves));
  if (answer.t >= tMin) return answer;
  return geometry.accelerator().intersect(query.ray, tMin, query.tMax);
}

bool shadowBlockedBy(const SceneGeometry& geometry, const ShadowQuery& query, const kdt::Hit& hit) {
  if (!hit.valid()) return false;
  return !query.toPoint ||
         shadowHitBeforeEnd(query.ray, geometry.triangle(hit.prim), hit.t, query.segmentEnd);
}

bool shadowBlocked(const SceneGeometry& geometry, const ShadowQuery& query) {
  if (!query.toPoint) return geometry.accelerator().occluded(query.ray, query.tMin, query.tMax);
  return shadowBlockedBy(
      geometry, query,
      pointLightAnswer(geometry, query,
                       geometry.accelerator().intersect(query.ray, query.tMin, query.tMax)));
}

bool shadowsPassThrough(const Scene& scene) {
  for (const Material& m : scene.materials)
    if (m.transmissiveShadows && anyPositive(m.kt)) return true;
  return false;
}

glm::vec3 shadowTransmittance(const SceneGeometry& geometry, const ShadowQuery& query,
                              const kdt::Hit& answer, bool passThrough) {
  const kdt::Hit closest = query.toPoint ? pointLightAnswer(geometry, query, answer) : answer;
  if (!shadowBlockedBy(geometry, query, closest)) return glm::vec3(1.0f);
  if (!passThrough) return glm::vec3(0.0f);
  // A directional light's answer may be any hit, not the closest: the walk starts again.
  return throughSurfaces(geometry, query,
                         query.toPoint
                             ? closest
                             : geometry.accelerator().intersect(query.ray, query.tMin, query.tMax));
}

glm::vec3 shadowTransmittanceOccluded(const SceneGeometry& geometry, const ShadowQuery& query,
                                      bool occluded, bool passThrough) {
  if (!occluded) return glm::vec3(1.0f);
  if (!passThrough) return glm::vec3(0.0f);
  return throughSurfaces(geometry, query,
                         geometry.accelerator().intersect(query.ray, query.tMin, query.tMax));
}

glm::vec3 shadowTransmittance(const SceneGeometry& geometry, const ShadowQuery& query,
                              bool passThrough) {
  if (!passThrough) return shadowBlocked(geometry, query) ? glm::vec3(0.0f) : glm::vec3(1.0f);
  kdt::Hit first = geometry.accelerator().intersect(query.ray, query.tMin, query.tMax);
  if (query.toPoint) first = pointLightAnswer(geometry, query, first);
  return throughSurfaces(geometry, query, first);
}

int secondaryRays(const SceneGeometry& geometry, const HitShading& s, const PathWeight& path,
                  const RaySkipping& skipping, SecondaryRay out[2], RayCounts& counts) {
  const SurfaceHit& hit = *s.hit;
  const Material& m = *hit.material;
  const glm::vec3 dir = s.dir;
  int count = 0;
  // Interpolated normals can send a reflected or refracted ray to the wrong side of the actual
  // triangle near silhouettes, where it would be trapped inside the object; there the geometric
  // normal decides instead.
  const glm::vec3 ng =
      glm::dot(hit.geometricNormal, dir) > 0.0f ? -hit.geometricNormal : hit.geometricNormal;
  // Entering or leaving is a property of the triangle's orientation, not of the interpolated
  // normal: the geometric normal points out of the object.
  const bool entering = glm::dot(dir, hit.geometricNormal) < 0.0f;
  const float eta = entering ? 1.0f / m.ior : m.ior;
  glm::vec3 reflectWeight = m.kr, transmitWeight = m.kt;
  if (m.fresnel) {
    const float f = fresnelDielectric(-glm::dot(s.n, dir), eta).unpolarised();
    reflectWeight = f * m.kr;
    transmitWeight = (1.0f - f) * m.kt;
  }
  if (anyPositive(m.kt)) {
    glm::vec3 refracted;
    bool through = refractDirection(dir, s.n, eta, refracted);
    if (through && glm::dot(refracted, ng) >= 0.0f)
      through = refractDirection(dir, ng, eta, refracted);
    if (through) {
      if (const PathWeight w = path.times(transmitWeight); worthTracing(w, skipping)) {
        ++counts.refraction;
        out[count++] = spawned(geometry, s, refracted, transmitWeight, w);
      } else {
        ++counts.skipped.refraction;
      }
    } else if (m.fresnel) {
      reflectWeight = m.kr;  // total internal reflection: F = 1
    } else {
      reflectWeight += m.kt;  // total internal reflection
    }
  }
  if (anyPositive(reflectWeight)) {
    if (const PathWeight w = path.times(reflectWeight); worthTracing(w, skipping)) {
      ++counts.reflection;
      glm::vec3 reflected = reflectDirection(dir, s.n);
      if (glm::dot(reflected, ng) <= 0.0f) reflected = reflectDirection(dir, ng);
      out[count++] = spawned(geometry, s, reflected, reflectWeight, w);
    } else {
      ++counts.skipped.reflection;
    }
  }
  return count;
}

glm::vec3 missRadiance(const Scene& scene, glm::vec3 dir) {
  return skyRadiance(scene.sky, scene.background, dir);
}

}  // namespace kdtrace
