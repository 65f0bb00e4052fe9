#include "scene/instances.h"

#include <cmath>

#include "kdtrace/error.h"

namespace kdtrace {

glm::mat4 instanceTransform(const glm::mat4& m, const std::string& where) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) throw InputError(where, "transform has a non-finite entry");
  const float det = glm::determinant(glm::mat3(m));
  if (!(std::fabs(det) > 0.0f) || !std::isfinite(det))
    throw InputError(where, "transform is singular (determinant " + std::to_string(det) + ")");
  glm::mat4 out = m;
  for (int c = 0; c < 4; ++c) out[c][3] = c == 3 ? 1.0f : 0.0f;
  return out;
}

Prototype takePrototype(Scene& scene, std::size_t firstMesh, std::size_t firstInstance) {
  std::vector<Mesh>& meshes = scene.meshes;
  // New places: the meshes not yet instanced first, then the instanced ones, each in their order,
  // so that each appended instance's range stays contiguous.
  std::vector<std::uint32_t> place(meshes.size() - firstMesh);
  std::uint32_t flat = 0;
  for (std::size_t i = firstMesh; i < meshes.size(); ++i)
    if (!meshes[i].instanced) place[i - firstMesh] = flat++;
  std::uint32_t next = flat;
  for (std::size_t i = firstMesh; i < meshes.size(); ++i)
    if (meshes[i].instanced) place[i - firstMesh] = next++;
  std::vector<Mesh> reordered(place.size());
  for (std::size_t i = 0; i < place.size(); ++i)
    reordered[place[i]] = std::move(meshes[firstMesh + i]);
  for (std::size_t i = 0; i < place.size(); ++i) {
    meshes[firstMesh + i] = std::move(reordered[i]);
    meshes[firstMesh + i].instanced = true;
  }
  Prototype p;
  if (flat > 0) p.parts.push_back({std::uint32_t(firstMesh), flat, glm::mat4(1.0f)});
  for (std::size_t k = firstInstance; k < scene.instances.size(); ++k) {
    const Instance& inner = scene.instances[k];
    const std::uint32_t first = std::uint32_t(firstMesh) + place[inner.firstMesh - firstMesh];
    p.parts.push_back({first, inner.meshCount, inner.objectToWorld});
  }
  scene.instances.resize(firstInstance);
  return p;
}

void placePrototype(Scene& scene, const Prototype& prototype, const glm::mat4& objectToWorld,
                    const std::string& where) {
  for (const PrototypePart& part : prototype.parts) {
    const glm::mat4 m = part.local == glm::mat4(1.0f) ? objectToWorld : objectToWorld * part.local;
    scene.instances.push_back({part.firstMesh, part.meshCount, instanceTransform(m, where)});
  }
}

}  // namespace kdtrace
