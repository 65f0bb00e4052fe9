// Scenes built in code for the instancing tests and measurements: a lopsided blob (mirroring or
// stretching it shows) placed by instances over a world-space ground plane.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace::ui {

/// A sphere of `segments` slices pushed out of shape, with smooth normals; no symmetry plane.
Mesh lopsidedBlob(int segments);

/// Camera, two lights, a ground plane (world space, material 1) and `blob` (material 0, marked
/// instanced) placed by `placements`.
Scene instancedScene(const Mesh& blob, const std::vector<glm::mat4>& placements);

/// Three placements: turned; mirrored in x; stretched unevenly and tilted.
std::vector<glm::mat4> threePlacements();

/// Gives `scene`'s material 0 a procedural normal map and the blob tangents.
void addNormalMap(Scene& scene);

}  // namespace kdtrace::ui
