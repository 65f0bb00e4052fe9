// Where the preview draws each mesh: a non-instanced mesh once, as stored (world space), an
// instanced one once per Scene::instances entry whose range holds it. Each placement carries what
// the vertex shader needs (gl/phong_shader.h), so that one instanced draw call per mesh draws all
// of its copies.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace::ui {

/// One copy of a mesh, laid out as the preview's per-instance vertex attributes read it.
struct Placement {
  glm::mat4 objectToWorld{1.0f};
  /// Inverse transpose of the linear part: moves normals so that they stay perpendicular to the
  /// surface under uneven scales (the tracer's N = A^-T n).
  glm::mat3 normalMatrix{1.0f};
  /// -1 where the map mirrors (negative determinant): the world triangles' winding is then the
  /// reverse of the object's, whose side stays the front one.
  float winding = 1.0f;
};

Placement placementOf(const glm::mat4& objectToWorld);

/// Per Scene::meshes entry, its placements in the order of Scene::instances; empty for an
/// instanced mesh that no instance places. Instance ranges past the end of Scene::meshes are cut
/// there.
std::vector<std::vector<Placement>> meshPlacements(const Scene& scene);

}  // namespace kdtrace::ui
