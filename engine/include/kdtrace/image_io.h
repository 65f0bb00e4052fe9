// Image files through OpenImageIO (the only file of ours that includes it).
#pragma once

#include <cstdint>
#include <filesystem>

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"

namespace kdtrace {

/// Linear [0,1] -> sRGB-encoded 8 bits, clamped.
std::uint8_t linearToSrgb8(float linear);
/// The packed 8-bit pixel both renderers show: R in the low byte, then G, B, and A = 255.
std::uint32_t packRgba8(glm::vec3 linear);

/// Writes `.png` (8-bit sRGB) or `.exr` (linear half/float RGB, plus depth/normal/id channels when
/// the image has AOVs). Writes a temporary file beside `path` and renames it at the end, so no
/// half-written file is ever left. Throws InputError naming the path on failure.
void writeImage(const std::filesystem::path& path, const Image& image);

/// One work unit of a split render (docs/cluster.md): the pixels of `window` within a
/// fullWidth x fullHeight image.
struct ImagePart {
  int fullWidth = 0, fullHeight = 0;
  TileRect window{0, 0, 0, 0};
  Image pixels;  ///< window-sized (and AOVs when the file has them)
};

/// Writes `window` of the full-size `image` as an `.exr` (float, exact) whose data window is
/// `window` and whose display window is the whole image, atomically like writeImage().
void writeImagePart(const std::filesystem::path& path, const Image& image, const TileRect& window);

/// Reads a file written by writeImagePart() (or any EXR: a plain one is a part covering itself).
/// Throws InputError naming the path.
ImagePart readImagePart(const std::filesystem::path& path);

/// Reads an image for use as a texture: sRGB-encoded 8/16-bit formats are decoded to linear,
/// float formats (EXR, HDR) taken as linear; grayscale is spread to RGB. With `linear` (data maps
/// such as normal maps) integer formats are value / max instead. Throws InputError.
Texture readTexture(const std::filesystem::path& path, bool linear = false);

/// Reads back an image as linear float RGB (for tests and comparisons). Throws InputError.
Image readImage(const std::filesystem::path& path);

}  // namespace kdtrace
