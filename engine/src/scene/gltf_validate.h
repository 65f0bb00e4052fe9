// The structure of a glTF file checked before tinygltf converts it: tinygltf reads a value of the
// wrong JSON type as absent (`"primitives": {}` gives a mesh with no triangles, without a word),
// so every part the loader reads is checked here for its JSON type and index range, and the first
// problem is reported with its JSON path, as the JSON scene reader does.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kdtrace {

/// Throws InputError naming `file` and the JSON path of the first problem (bad JSON, asset.version
/// not 2.x, a wrong type, an index out of range, an extensionsRequired entry not implemented, a
/// buffer or image file that cannot be read). Appends to `warnings` ("FILE: ...") what is accepted
/// but ignored: optional extensions not implemented, texture references of index -1.
void validateGltf(const std::filesystem::path& file, bool binary,
                  std::vector<std::string>& warnings);

/// The extensions the loader implements (the rest of extensionsUsed is ignored).
const std::vector<std::string>& implementedGltfExtensions();

}  // namespace kdtrace
