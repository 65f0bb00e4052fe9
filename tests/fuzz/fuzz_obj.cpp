// libFuzzer target: Wavefront OBJ files (obj_loader.cpp on top of tinyobjloader, mesh clean-up).
#include "fuzz_load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kdtrace::fuzz::loadBytes("mesh.obj", data, size);
  return 0;
}
