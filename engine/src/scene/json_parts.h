// Readers for the parts of a JSON scene that build something beyond plain values: lights, the
// sky, terrain objects and render hints (docs/scene-format.md). scene_json.cpp calls them.
#pragma once

#include <filesystem>
#include <string>

#include "kdtrace/scene.h"
#include "scene/json_reader.h"

namespace kdtrace::jsonscene {

/// One entry of "lights" (point, directional or spot), at key path `where`.
Light readLight(const Reader& r, const json& j, const std::string& where);

/// The top-level "sky" object; image paths are relative to `folder`.
Sky readSky(const Reader& r, const json& j, const std::filesystem::path& folder);

/// The top-level "render" object: the settings the scene suggests (Scene::render).
RenderHints readRenderHints(const Reader& r, const json& j);

/// An object's "terrain" value, as a mesh in object space (before the object's transform).
Mesh readTerrain(const Reader& r, const json& j, const std::string& where,
                 const std::filesystem::path& folder);

}  // namespace kdtrace::jsonscene
