#include "tiles.h"

#include <charconv>
#include <vector>

#include "kdtrace/error.h"
#include "kdtrace/image_io.h"

namespace kdtrace::cli {
namespace {

/// Integers separated by `separator`, nothing else (no signs, spaces or empty fields).
std::vector<int> parseInts(const std::string& text, char separator, const std::string& option) {
  std::vector<int> values;
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    int v = 0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || v < 0) break;
    values.push_back(v);
    if (next == end) return values;
    if (*next != separator) break;
    p = next + 1;
  }
  throw InputError(option, "cannot parse '" + text + "'");
}

}  // namespace

void addWorkUnitOptions(CLI::App& cmd, WorkUnitArgs& args) {
  CLI::Option* tile = cmd.add_option(
      "--tile", args.tile,
      "Render only part I/N (0 <= I < N): horizontal band I of N, in whole rows of tiles; "
      "written as an EXR part for `kdtrace merge`");
  CLI::Option* crop = cmd.add_option(
      "--crop", args.crop,
      "Render only the pixels x0 <= x < x1, y0 <= y < y1 (x0,y0,x1,y1); written as an EXR part");
  tile->excludes(crop);
}

TileRect tileBand(int index, int count, int width, int height, int tileSize) {
  const int rows = (height + tileSize - 1) / tileSize;
  if (count < 1 || index < 0 || index >= count)
    throw InputError("--tile", "I/N needs 0 <= I < N, got " + std::to_string(index) + "/" +
                                   std::to_string(count));
  if (count > rows)
    throw InputError("--tile", "N = " + std::to_string(count) + " exceeds the " +
                                   std::to_string(rows) + " rows of " + std::to_string(tileSize) +
                                   "-pixel tiles of a " + std::to_string(height) +
                                   "-pixel-high image");
  const long long r0 = static_cast<long long>(index) * rows / count;
  const long long r1 = static_cast<long long>(index + 1) * rows / count;
  return {0, int(r0) * tileSize, width, std::min(height, int(r1) * tileSize)};
}

TileRect resolveWorkUnit(const WorkUnitArgs& args, int width, int height, int tileSize) {
  if (!args.tile.empty()) {
    const std::vector<int> v = parseInts(args.tile, '/', "--tile");
    if (v.size() != 2) throw InputError("--tile", "expected I/N, got '" + args.tile + "'");
    return tileBand(v[0], v[1], width, height, tileSize);
  }
  if (args.crop.empty()) return {0, 0, 0, 0};
  const std::vector<int> v = parseInts(args.crop, ',', "--crop");
  if (v.size() != 4) throw InputError("--crop", "expected x0,y0,x1,y1, got '" + args.crop + "'");
  const TileRect r{v[0], v[1], v[2], v[3]};
  if (r.empty() || r.x1 > width || r.y1 > height)
    throw InputError("--crop", "'" + args.crop + "' is not a non-empty rectangle inside the " +
                                   std::to_string(width) + "x" + std::to_string(height) + " image");
  return r;
}

void writeRenderOutput(const std::filesystem::path& path, const Image& image,
                       const TileRect& crop) {
  if (crop.empty())
    writeImage(path, image);
  else
    writeImagePart(path, image, crop);
}

}  // namespace kdtrace::cli
