#include "mesh_placements.h"

#include <algorithm>
#include <cstddef>

namespace kdtrace::ui {

Placement placementOf(const glm::mat4& objectToWorld) {
  const glm::mat3 linear(objectToWorld);
  Placement p;
  p.objectToWorld = objectToWorld;
  p.normalMatrix = glm::transpose(glm::inverse(linear));
  p.winding = glm::determinant(linear) < 0.0f ? -1.0f : 1.0f;
  return p;
}

std::vector<std::vector<Placement>> meshPlacements(const Scene& scene) {
  std::vector<std::vector<Placement>> out(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (!scene.meshes[m].instanced) out[m].push_back(Placement{});
  for (const Instance& instance : scene.instances) {
    const Placement p = placementOf(instance.objectToWorld);
    const std::size_t first = std::min<std::size_t>(instance.firstMesh, scene.meshes.size());
    const std::size_t last = std::min(first + instance.meshCount, scene.meshes.size());
    for (std::size_t m = first; m < last; ++m)
      if (scene.meshes[m].instanced) out[m].push_back(p);
  }
  return out;
}

}  // namespace kdtrace::ui
