// Which glTF meshes become instances: a mesh that one node uses is flattened into the scene as it
// always was; a mesh that several nodes use is stored once in the file's object space and placed by
// one Instance per node. Kept apart from gltf_loader.cpp, which alone includes tinygltf.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// A node's mesh and the node's world matrix (the import transform included).
struct GltfMeshUse {
  int mesh = -1;
  glm::mat4 world{1.0f};
};

/// Adds `uses` to `scene` in their order. `append(mesh, m)` appends glTF mesh `mesh`'s primitives
/// with `m` applied; it is called once per mesh used once (with its node's matrix) and once per
/// mesh used more than once (with the identity: those meshes are then marked instanced and get one
/// Instance per use). Transforms that cannot place an instance throw InputError naming `where`.
void placeGltfMeshes(Scene& scene, const std::vector<GltfMeshUse>& uses,
                     const std::function<void(int mesh, const glm::mat4& m)>& append,
                     const std::string& where);

}  // namespace kdtrace
