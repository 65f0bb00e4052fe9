// The JSON scene format (docs/scene-format.md) through nlohmann-json, the only file that includes
// it. Strict: unknown keys, wrong types, missing fields and absurd values are InputErrors that name
// the key, e.g. `objects[2].material: unknown material "gold"`.
#pragma once

#include <filesystem>

#include "kdtrace/scene.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace {

Scene loadJsonScene(const std::filesystem::path& file, const LoadOptions& options);

}  // namespace kdtrace
