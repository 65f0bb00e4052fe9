// glTF 2.0 (.gltf and .glb) through tinygltf 2.7 (the only file that includes it).
#pragma once

#include <filesystem>

#include "kdtrace/scene.h"
#include "scene/mesh_utils.h"

namespace kdtrace {

/// Appends the default scene's meshes (one Mesh per primitive, in node order) with the node
/// transforms applied; a mesh that several nodes use is stored once, instanced, with one Instance
/// per node (gltf_instances.h). Without a material override it also appends its materials (PBR
/// mapped to Phong) and base-colour textures. With `withCameraAndLights` it also takes the first
/// perspective camera and the KHR_lights_punctual lights. External files must stay inside the
/// file's folder.
void appendGltf(Scene& scene, const std::filesystem::path& file, const MeshImport& import,
                bool withCameraAndLights = false);

/// The glTF file as a whole scene; a framing camera and a default light where it has none.
Scene loadGltfScene(const std::filesystem::path& file, const LoadOptions& options);

}  // namespace kdtrace
