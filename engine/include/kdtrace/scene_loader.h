// Scene and mesh loading. Every failure is an InputError that names the file and the problem.
#pragma once

#include <filesystem>

#include "kdtrace/scene.h"

namespace kdtrace {

struct LoadOptions {
  /// Keep degenerate triangles instead of dropping them, so that triangle ids are exactly the
  /// file's order (the `kdtrace rays` mode).
  bool keepDegenerate = false;
};

/// Loads a `.json` scene, or a `.gltf`/`.glb`/`.obj` file as a whole scene (with a default camera
/// and light where the file has none).
Scene loadScene(const std::filesystem::path& path, const LoadOptions& options = {});

/// The scene `kdtrace render` uses without arguments: scenes/default.json.
std::filesystem::path defaultScenePath();

}  // namespace kdtrace
