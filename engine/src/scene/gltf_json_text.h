// The JSON text of a glTF file: the whole of a .gltf, or the JSON chunk of a binary .glb
// (glTF 2.0 specification, section "GLB File Format Specification"), read without the rest of
// the file so that the structure can be checked before anything large is loaded.
#pragma once

#include <filesystem>
#include <string>

namespace kdtrace {

struct GltfJsonText {
  std::string json;
  bool hasBinaryChunk = false;  ///< a .glb's BIN chunk, which buffers[0] may use without a uri
};

/// Throws InputError naming `file` when a .glb's header or chunks are malformed.
GltfJsonText readGltfJsonText(const std::filesystem::path& file, bool binary);

}  // namespace kdtrace
