#include "kdtrace/flatten.h"

#include "scene/mesh_utils.h"

namespace kdtrace {

Scene flattenInstances(const Scene& scene) {
  Scene flat = scene;
  flat.meshes.clear();
  flat.instances.clear();
  for (const Mesh& mesh : scene.meshes)
    if (!mesh.instanced) flat.meshes.push_back(mesh);
  const std::string where = scene.source.empty() ? std::string("scene") : scene.source.string();
  for (const Instance& instance : scene.instances)
    for (std::uint32_t m = instance.firstMesh; m < instance.firstMesh + instance.meshCount; ++m) {
      Mesh copy = scene.meshes[m];
      copy.instanced = false;
      transformMesh(copy, instance.objectToWorld, where);
      flat.meshes.push_back(std::move(copy));
    }
  return flat;
}

}  // namespace kdtrace
