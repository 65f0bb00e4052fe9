#include "render/tiling.h"

#include <algorithm>
#include <string>

#include "kdtrace/error.h"

namespace kdtrace {
namespace {

constexpr int kMaxSide = 65536;
constexpr long long kMaxPixels = 1ll << 28;

}  // namespace

void validate(const RenderSettings& s, int width, int height) {
  if (width <= 0 || width > kMaxSide)
    throw InputError("--width", "must be in [1, 65536], got " + std::to_string(width));
  if (height <= 0 || height > kMaxSide)
    throw InputError("--height", "must be in [1, 65536], got " + std::to_string(height));
  if (static_cast<long long>(width) * height > kMaxPixels)
    throw InputError("--width", "image of " + std::to_string(width) + "x" + std::to_string(height) +
                                    " exceeds 2^28 pixels");
  if (s.spp < 1 || s.spp > kMaxSamplesPerPixel)
    throw InputError("--spp", "must be in [1, 65536], got " + std::to_string(s.spp));
  if (!(s.aaThreshold >= 0.0f && s.aaThreshold <= 1.0f))
    throw InputError("--aa-threshold", "must be in [0, 1], got " + std::to_string(s.aaThreshold));
  if (s.maxDepth < 0 || s.maxDepth > kMaxRecursionDepth)
    throw InputError("--depth", "must be in [0, 64], got " + std::to_string(s.maxDepth));
  if (s.threads < 0 || s.threads > 4096)
    throw InputError("--threads", "must be in [0, 4096], got " + std::to_string(s.threads));
  if (s.tileSize < 1 || s.tileSize > 4096)
    throw InputError("--tile-size", "must be in [1, 4096], got " + std::to_string(s.tileSize));
  if (!(s.minWeight >= 0.0f && s.minWeight <= 1.0f))
    throw InputError("--min-weight", "must be in [0, 1], got " + std::to_string(s.minWeight));
}

void validateCrop(const TileRect& c, int width, int height) {
  if (c.x0 == 0 && c.y0 == 0 && c.x1 == 0 && c.y1 == 0) return;  // the whole image
  if (c.empty() || c.x0 < 0 || c.y0 < 0 || c.x1 > width || c.y1 > height)
    throw InputError("--crop", std::to_string(c.x0) + "," + std::to_string(c.y0) + "," +
                                   std::to_string(c.x1) + "," + std::to_string(c.y1) +
                                   " is not a non-empty rectangle inside the " +
                                   std::to_string(width) + "x" + std::to_string(height) + " image");
}

TileRect TileGrid::rect(int tile) const {
  const int tx = tile % cols, ty = tile / cols;
  return {tx * size, ty * size, std::min(width, (tx + 1) * size),
          std::min(height, (ty + 1) * size)};
}

TileGrid makeTileGrid(int width, int height, int tileSize) {
  return {width, height, tileSize, (width + tileSize - 1) / tileSize,
          (height + tileSize - 1) / tileSize};
}

std::vector<TileRect> tilesToRender(const TileGrid& grid, const TileRect& crop) {
  std::vector<TileRect> tiles;
  for (int t = 0; t < grid.count(); ++t) {
    TileRect r = grid.rect(t);
    if (!crop.empty())
      r = {std::max(r.x0, crop.x0), std::max(r.y0, crop.y0), std::min(r.x1, crop.x1),
           std::min(r.y1, crop.y1)};
    if (!r.empty()) tiles.push_back(r);
  }
  return tiles;
}

}  // namespace kdtrace
