// Built-in meshes for JSON scenes, in object space, with outward unit normals and UVs.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// UV sphere centred at the origin: `segments` slices around Y, segments/2 stacks (segments >= 3).
/// Poles are single vertices, so no degenerate triangles are made.
Mesh makeSphere(float radius, int segments);

/// Axis-aligned box centred at the origin with edge lengths `size`; 24 vertices so that each face
/// has its own flat normal and a full [0,1]² UV square.
Mesh makeBox(glm::vec3 size);

/// Rectangle in the XZ plane centred at the origin, normal +Y, extents size.x by size.y.
Mesh makePlane(glm::vec2 size);

}  // namespace kdtrace
