// libFuzzer target: glTF 2.0, both the JSON form and the binary container. An input that starts
// with the GLB magic "glTF" is saved as .glb, anything else as .gltf, so that one corpus exercises
// both of tinygltf's parsers and our accessor checks behind them.
#include <cstring>

#include "fuzz_load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  kdtrace::fuzz::loadBytes(binary ? "scene.glb" : "scene.gltf", data, size);
  return 0;
}
