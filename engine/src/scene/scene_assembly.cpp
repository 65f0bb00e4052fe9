#include "scene/scene_assembly.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "kdtrace/scene_bounds.h"
#include "scene/referenced_file.h"

namespace kdtrace {

int addTextureFile(Scene& scene, const std::filesystem::path& file, Texture::Wrap wrapS,
                   Texture::Wrap wrapT, bool linear) {
  const std::string key = file.lexically_normal().string();
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    if (t.name == key && t.wrapS == wrapS && t.wrapT == wrapT && t.linear == linear) return int(i);
  }
  requireRegularFile(file);
  Texture texture = readTexture(file, linear);
  texture.name = key;
  texture.wrapS = wrapS;
  texture.wrapT = wrapT;
  scene.textures.push_back(std::move(texture));
  return int(scene.textures.size()) - 1;
}

Camera framingCamera(const Scene& scene) {
  const Bounds bounds = worldBounds(scene);
  glm::vec3 lo = bounds.lo, hi = bounds.hi;
  if (bounds.empty()) lo = hi = glm::vec3(0.0f);  // nothing to frame
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);

  Camera camera;
  const float halfFov = 0.5f * camera.fovY * std::numbers::pi_v<float> / 180.0f;
  // 1.1: a margin so that the silhouette does not touch the frame.
  const float distance = 1.1f * radius / std::sin(halfFov);
  camera.lookAt = centre;
  camera.position = centre + distance * glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));
  camera.up = {0.0f, 1.0f, 0.0f};
  return camera;
}

Light defaultLight(const Camera& camera) {
  Light light;
  light.type = Light::Type::Directional;
  const glm::vec3 forward = glm::normalize(camera.lookAt - camera.position);
  glm::vec3 right = glm::cross(forward, camera.up);
  right = glm::length(right) > 0.0f ? glm::normalize(right) : glm::vec3(1, 0, 0);
  const glm::vec3 up = glm::cross(right, forward);
  light.direction = glm::normalize(forward - 0.5f * right - 0.7f * up);
  light.intensity = glm::vec3(1.0f);
  return light;
}

}  // namespace kdtrace
