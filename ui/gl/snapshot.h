// Writing what the viewer shows to image files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "kdtrace/render.h"

namespace kdtrace::ui {

/// Writes packed RGBA8 pixels (row 0 at the top) as an RGB PNG, byte for byte; throws InputError.
void writePackedPng(const std::filesystem::path& path, int width, int height,
                    const std::vector<std::uint32_t>& rgba);

/// Packed sRGB8 pixels decoded to a linear Image (for writeImage, e.g. an EXR of the preview).
Image decodePacked(int width, int height, const std::vector<std::uint32_t>& rgba);

/// PNG through writePackedPng; EXR (or PNG) of `linear` through kdtrace::writeImage when given.
void saveView(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint32_t>& rgba, const Image* linear);

}  // namespace kdtrace::ui
