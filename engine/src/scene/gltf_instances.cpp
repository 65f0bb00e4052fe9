#include "scene/gltf_instances.h"

#include <map>

#include "scene/instances.h"

namespace kdtrace {

void placeGltfMeshes(Scene& scene, const std::vector<GltfMeshUse>& uses,
                     const std::function<void(int mesh, const glm::mat4& m)>& append,
                     const std::string& where) {
  std::map<int, std::size_t> useCount;
  for (const GltfMeshUse& u : uses) ++useCount[u.mesh];
  struct Range {
    std::uint32_t first = 0, count = 0;
  };
  std::map<int, Range> stored;  // meshes used more than once, once appended
  for (const GltfMeshUse& u : uses) {
    if (useCount[u.mesh] == 1) {
      append(u.mesh, u.world);
      continue;
    }
    auto it = stored.find(u.mesh);
    if (it == stored.end()) {
      const std::size_t first = scene.meshes.size();
      append(u.mesh, glm::mat4(1.0f));
      for (std::size_t i = first; i < scene.meshes.size(); ++i) scene.meshes[i].instanced = true;
      it = stored
               .emplace(u.mesh,
                        Range{std::uint32_t(first), std::uint32_t(scene.meshes.size() - first)})
               .first;
    }
    // A mesh of only points or lines stores nothing: there is nothing to place.
    if (it->second.count > 0)
      scene.instances.push_back(
          {it->second.first, it->second.count, instanceTransform(u.world, where)});
  }
}

}  // namespace kdtrace
