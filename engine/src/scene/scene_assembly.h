// Steps every loader shares when it puts parts into a Scene: textures read once per file, and a
// camera and light for files (OBJ, glTF) that do not bring their own.
#pragma once

#include <filesystem>
#include <string>

#include "kdtrace/scene.h"

namespace kdtrace {

/// The index of the texture read from `file` (through readTexture, as data when `linear`), reading
/// it only the first time a scene asks for it. Throws InputError (see requireRegularFile,
/// readTexture).
int addTextureFile(Scene& scene, const std::filesystem::path& file,
                   Texture::Wrap wrapS = Texture::Wrap::Repeat,
                   Texture::Wrap wrapT = Texture::Wrap::Repeat, bool linear = false);

/// A camera looking at the centre of the meshes' bounding box from +Z (a little above), far enough
/// that the whole bounding sphere fits the vertical field of view.
Camera framingCamera(const Scene& scene);

/// A white directional light shining from over the camera's shoulder.
Light defaultLight(const Camera& camera);

}  // namespace kdtrace
