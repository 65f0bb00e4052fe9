#include "kdtrace/scene_loader.h"

#include <algorithm>
#include <cctype>

#include "kdtrace/error.h"
#include "scene/gltf_loader.h"
#include "scene/mesh_file.h"
#include "scene/obj_loader.h"
#include "scene/referenced_file.h"
#include "scene/scene_json.h"
#include "scene/tangents.h"

namespace kdtrace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void appendMeshFile(Scene& scene, const fs::path& file, const MeshImport& import) {
  requireRegularFile(file);
  const std::string ext = lowerExtension(file);
  if (ext == ".obj") return appendObj(scene, file, import);
  if (ext == ".gltf" || ext == ".glb") return appendGltf(scene, file, import);
  throw InputError(file.string(),
                   "unsupported mesh format \"" + ext + "\" (expected .obj, .gltf or .glb)");
}

namespace {

Scene loadByExtension(const fs::path& path, const LoadOptions& options) {
  requireRegularFile(path);
  const std::string ext = lowerExtension(path);
  if (ext == ".json") return loadJsonScene(path, options);
  if (ext == ".obj") return loadObjScene(path, options);
  if (ext == ".gltf" || ext == ".glb") return loadGltfScene(path, options);
  throw InputError(path.string(), "unsupported scene format \"" + ext +
                                      "\" (expected .json, .obj, .gltf or .glb)");
}

}  // namespace

Scene loadScene(const fs::path& path, const LoadOptions& options) {
  Scene scene = loadByExtension(path, options);
  addMissingTangents(scene);
  // Still rendered: a sky or background alone is a valid picture.
  if (scene.triangleCount() == 0)
    scene.loadStats.warnings.push_back(path.string() +
                                       ": the scene has no triangles: only the background is seen");
  return scene;
}

fs::path defaultScenePath() {
  return fs::path(KDTRACE_SCENES_DIR) / "default.json";
}

}  // namespace kdtrace
