// Shared body of the loader fuzz targets. The loaders read paths, not bytes, so each input is
// written to a file in a private temporary folder and loaded with kdtrace::loadScene. An
// InputError is the expected answer to bad input; any other exception escapes to libFuzzer, which
// reports it as a crash, as it does for sanitizer findings, leaks, timeouts and out-of-memory.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "kdtrace/error.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace::fuzz {

/// A folder of its own per fuzzing process (libFuzzer may run several jobs side by side).
inline const std::filesystem::path& workFolder() {
  static const std::filesystem::path folder = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "kdtrace-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    return std::filesystem::path(pattern);
  }();
  return folder;
}

inline void loadBytes(const std::string& fileName, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = workFolder() / fileName;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();  // the fuzzer's own folder is broken: not a finding of the loader
  }
  try {
    const Scene scene = loadScene(file);
    (void)scene;
  } catch (const InputError&) {
    // Expected: the input was refused with a message.
  }
}

}  // namespace kdtrace::fuzz
