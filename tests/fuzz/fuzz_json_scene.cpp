// libFuzzer target: JSON scene files (scene_json.cpp and, through "mesh" and "shape" objects, the
// scene assembly and mesh clean-up).
#include "fuzz_load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kdtrace::fuzz::loadBytes("scene.json", data, size);
  return 0;
}
