#include "view_projection.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

namespace kdtrace::ui {

glm::mat4 viewMatrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.lookAt, camera.up);
}

glm::mat4 projectionMatrix(const Camera& camera, const DepthRange& depth) {
  const float aspect = float(camera.width) / float(std::max(camera.height, 1));
  return glm::perspective(glm::radians(camera.fovY), aspect, depth.nearPlane, depth.farPlane);
}

DepthRange depthRangeFor(const Bounds& world, const Camera& camera) {
  if (world.empty()) return {};
  const glm::vec3 lo = world.lo, hi = world.hi;
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo) * 1.01f + 1e-3f;
  const float distance = glm::length(centre - camera.position);
  const float farPlane = distance + radius;
  // A near plane very close to the eye wastes depth precision; 1e-4 of the far plane keeps 24-bit
  // depth good enough for scenes seen from inside.
  const float nearPlane = std::max(distance - radius, farPlane * 1e-4f);
  return {nearPlane, farPlane};
}

DepthRange depthRangeFor(const Scene& scene, const Camera& camera) {
  return depthRangeFor(worldBounds(scene), camera);
}

glm::vec2 projectToPixel(const Camera& camera, glm::vec3 world) {
  const glm::vec4 clip = projectionMatrix(camera, depthRangeFor(Scene{}, camera)) *
                         viewMatrix(camera) * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * float(camera.width),
          (0.5f - ndc.y * 0.5f) * float(camera.height)};
}

}  // namespace kdtrace::ui
