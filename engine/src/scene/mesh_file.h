// Mesh files by extension (.obj, .gltf, .glb), for JSON scene objects and whole-file scenes.
#pragma once

#include <filesystem>

#include "kdtrace/scene.h"
#include "scene/mesh_utils.h"

namespace kdtrace {

/// Lower-case extension with the dot, e.g. ".glb".
std::string lowerExtension(const std::filesystem::path& file);

/// Appends the meshes of an OBJ or glTF file; throws InputError for other extensions.
void appendMeshFile(Scene& scene, const std::filesystem::path& file, const MeshImport& import);

}  // namespace kdtrace
