// Work units of a split render: `--tile I/N` (horizontal band I of N, in whole rows of tiles) or
// `--crop x0,y0,x1,y1`. Every pixel's samples depend only on (seed, pixel, sample index), so parts
// rendered anywhere and merged with `kdtrace merge` equal a single render bit for bit
// (docs/cluster.md).
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "kdtrace/render.h"

namespace kdtrace::cli {

struct WorkUnitArgs {
  std::string tile;  ///< "I/N", 0 <= I < N
  std::string crop;  ///< "x0,y0,x1,y1", half-open
  bool given() const { return !tile.empty() || !crop.empty(); }
};

/// --tile and --crop (mutually exclusive).
void addWorkUnitOptions(CLI::App& cmd, WorkUnitArgs& args);

/// Band `index` of `count`: tile rows [index*R/count, (index+1)*R/count) of the R rows of
/// `tileSize`-pixel tiles, the full width. Throws InputError when count exceeds R.
TileRect tileBand(int index, int count, int width, int height, int tileSize);

/// The rectangle the arguments name in a width x height image; empty when neither is given.
/// Throws InputError for malformed or out-of-range values.
TileRect resolveWorkUnit(const WorkUnitArgs& args, int width, int height, int tileSize);

/// The whole image (empty crop) as writeImage() writes it, or the crop as an EXR part.
void writeRenderOutput(const std::filesystem::path& path, const Image& image, const TileRect& crop);

}  // namespace kdtrace::cli
