// Readers for the parts of a JSON scene that build something beyond plain values: lights, the
// sky, objects (transforms, shapes, terrains, instances, scatters) and render hints
// (docs/scene-format.md). scene_json.cpp calls them.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"
#include "kdtrace/scene_loader.h"
#include "scene/json_reader.h"
#include "scene/scatter.h"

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

/// An object's "transform": translate · rotate · scale or a matrix, refused when singular.
glm::mat4 readCheckedTransform(const Reader& r, const json& j, const std::string& where);

/// A "shape" object's mesh (sphere, box or plane), in object space.
Mesh readShape(const Reader& r, const json& j, const std::string& where);

/// A "scatter" object's value: which object to place, on which, and how.
struct ScatterObject {
  std::string of, on;
  ScatterSettings settings;
};
ScatterObject readScatter(const Reader& r, const json& j, const std::string& where);

/// The top-level "objects" into `scene`: `materials` maps the scene's material names to indices;
/// paths are relative to `folder`.
void readObjects(const Reader& r, Scene& scene, const json& objects,
                 const std::map<std::string, int>& materials, const std::filesystem::path& folder,
                 const LoadOptions& options);

}  // namespace kdtrace::jsonscene
