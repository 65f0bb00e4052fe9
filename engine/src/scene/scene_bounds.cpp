#include "kdtrace/scene_bounds.h"

#include <cmath>
#include <vector>

namespace kdtrace {

Bounds meshBounds(const Mesh& mesh) {
  Bounds b;
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = mesh.positions[t[k]];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) b.extend(p);
    }
  return b;
}

Bounds transformedBounds(const Bounds& objectBounds, const glm::mat4& objectToWorld) {
  Bounds b;
  if (objectBounds.empty()) return b;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? objectBounds.hi.x : objectBounds.lo.x,
                      (corner & 2) ? objectBounds.hi.y : objectBounds.lo.y,
                      (corner & 4) ? objectBounds.hi.z : objectBounds.lo.z);
    b.extend(glm::vec3(objectToWorld * glm::vec4(p, 1.0f)));
  }
  return b;
}

Bounds worldBounds(const Scene& scene) {
  // Each mesh's box once: ten thousand instances of one mesh must not read it ten thousand times.
  std::vector<Bounds> meshes;
  meshes.reserve(scene.meshes.size());
  for (const Mesh& mesh : scene.meshes) meshes.push_back(meshBounds(mesh));
  Bounds b;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (!scene.meshes[m].instanced) b.extend(meshes[m]);
  for (const Instance& instance : scene.instances) {
    Bounds object;
    for (std::uint32_t k = 0; k < instance.meshCount; ++k)
      object.extend(meshes[std::size_t(instance.firstMesh) + k]);
    b.extend(transformedBounds(object, instance.objectToWorld));
  }
  return b;
}

}  // namespace kdtrace
