// Instances as the loaders make them: a geometry stored once in object space (a prototype) and
// placed by transforms (Scene::instances), for JSON objects placed more than once and glTF meshes
// that several nodes use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// Instanced meshes Scene::meshes[firstMesh, firstMesh + meshCount) at `local` in the prototype's
/// space.
struct PrototypePart {
  std::uint32_t firstMesh = 0, meshCount = 0;
  glm::mat4 local{1.0f};
};

/// One geometry placed by instances: a mesh file's meshes (several parts where a glTF file itself
/// places a mesh several times), or a shape's or terrain's one mesh.
struct Prototype {
  std::vector<PrototypePart> parts;
};

/// `m` as an Instance's objectToWorld: throws InputError naming `where` unless it is finite and
/// invertible. Its last row is set to 0 0 0 1, which flattening (transformMesh) ignores too.
glm::mat4 instanceTransform(const glm::mat4& m, const std::string& where);

/// Turns the meshes from `firstMesh` on and the instances from `firstInstance` on, which a loader
/// has just appended in object space (identity import transform), into a prototype: the meshes
/// not yet instanced come first as one part at the identity, each appended instance becomes a
/// part, the instances are removed, and every mesh from `firstMesh` on is marked instanced.
Prototype takePrototype(Scene& scene, std::size_t firstMesh, std::size_t firstInstance);

/// One Instance per part, objectToWorld · part.local.
void placePrototype(Scene& scene, const Prototype& prototype, const glm::mat4& objectToWorld,
                    const std::string& where);

}  // namespace kdtrace
