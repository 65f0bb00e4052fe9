// The settings check and the tile list shared by the one-shot renderer (render.cpp) and the
// progressive one (progressive.cpp), so that both trace exactly the same pixels.
#pragma once

#include <vector>

#include "kdtrace/progressive.h"
#include "kdtrace/render.h"

namespace kdtrace {

/// Throws InputError naming the option for absurd settings at the resolved image size.
void validate(const RenderSettings& s, int width, int height);

/// Throws InputError unless the crop is empty (the whole image) or a rectangle inside the image.
void validateCrop(const TileRect& c, int width, int height);

struct TileGrid {
  int width, height, size, cols, rows;
  int count() const { return cols * rows; }
  TileRect rect(int tile) const;
};

TileGrid makeTileGrid(int width, int height, int tileSize);

/// The grid's tiles clipped to the crop, those that meet it only. The grid stays aligned to the
/// whole image so a crop renders exactly the pixels a full render would (docs/cluster.md).
std::vector<TileRect> tilesToRender(const TileGrid& grid, const TileRect& crop);

}  // namespace kdtrace
