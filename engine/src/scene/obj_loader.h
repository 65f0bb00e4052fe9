// Wavefront OBJ/MTL through tinyobjloader (the only file that includes it).
#pragma once

#include <filesystem>

#include "kdtrace/scene.h"
#include "scene/mesh_utils.h"

namespace kdtrace {

/// Appends the OBJ's meshes (and, without a material override, its MTL materials and map_Kd
/// textures) to `scene`. Polygons are fan-triangulated; one Mesh is made per run of consecutive
/// faces that share a shape and a material, so triangle ids follow the file's face order.
void appendObj(Scene& scene, const std::filesystem::path& file, const MeshImport& import);

/// The OBJ as a whole scene, with a framing camera and a default light.
Scene loadObjScene(const std::filesystem::path& file, const LoadOptions& options);

}  // namespace kdtrace
