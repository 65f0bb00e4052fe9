#include <algorithm>
#include <cctype>

#include "kdtrace/image_io.h"
#include "scene/json_parts.h"
#include "scene/referenced_file.h"
#include "scene/terrain.h"

namespace kdtrace::jsonscene {
namespace {

namespace fs = std::filesystem;

NoiseParams readNoise(const Reader& r, const json& j, const std::string& w) {
  r.keys(j, w, {"seed", "octaves", "frequency", "persistence", "flat_centre"});
  NoiseParams p;
  if (const json* v = find(j, "seed")) {
    const int seed = r.integer(*v, w + ".seed");
    if (seed < 0) r.fail(w + ".seed", "must not be negative");
    p.seed = std::uint32_t(seed);
  }
  if (const json* v = find(j, "octaves")) p.octaves = r.integer(*v, w + ".octaves");
  if (p.octaves < 1 || p.octaves > 16) r.fail(w + ".octaves", "must be in [1, 16]");
  if (const json* v = find(j, "frequency")) p.frequency = r.number(*v, w + ".frequency");
  if (!(p.frequency > 0.0f && p.frequency <= 1e4f)) r.fail(w + ".frequency", "must be in (0, 1e4]");
  if (const json* v = find(j, "persistence")) p.persistence = r.number(*v, w + ".persistence");
  if (!(p.persistence > 0.0f && p.persistence <= 1.0f))
    r.fail(w + ".persistence", "must be in (0, 1]");
  if (const json* v = find(j, "flat_centre")) p.flatCentre = r.number(*v, w + ".flat_centre");
  if (!(p.flatCentre >= 0.0f && p.flatCentre < 1.0f))
    r.fail(w + ".flat_centre", "must be in [0, 1)");
  return p;
}

HeightGrid readHeightmap(const Reader& r, const std::string& path, int resolution,
                         const std::string& w, const fs::path& folder) {
  const fs::path file = resolveReference(r.file(), w, folder, path, Reach::Anywhere);
  try {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    // readTexture decodes integer formats from sRGB; float formats hold heights as they are.
    const bool encoded = ext != ".exr" && ext != ".hdr";
    return heightGridFromImage(readTexture(file), resolution, encoded);
  } catch (const InputError& e) {
    r.fail(w, e.what());
  }
}

}  // namespace

Mesh readTerrain(const Reader& r, const json& j, const std::string& w, const fs::path& folder) {
  r.keys(j, w, {"heightmap", "noise", "size", "height", "resolution", "uv_repeat"});
  const json* heightmap = find(j, "heightmap");
  const json* noise = find(j, "noise");
  if (bool(heightmap) == bool(noise)) r.fail(w, "needs exactly one of \"heightmap\" or \"noise\"");
  TerrainShape shape;
  if (const json* s = find(j, "size"))
    shape.size = s->is_number() ? glm::vec2(r.number(*s, w + ".size")) : r.vec<2>(*s, w + ".size");
  if (!(shape.size.x > 0.0f && shape.size.y > 0.0f)) r.fail(w + ".size", "must be positive");
  if (const json* h = find(j, "height")) shape.height = r.number(*h, w + ".height");
  if (const json* u = find(j, "uv_repeat")) shape.uvRepeat = r.number(*u, w + ".uv_repeat");
  if (!(shape.uvRepeat > 0.0f)) r.fail(w + ".uv_repeat", "must be positive");
  int resolution = heightmap ? 0 : 128;
  if (const json* v = find(j, "resolution")) {
    resolution = r.integer(*v, w + ".resolution");
    if (resolution < 2 || resolution > 4096) r.fail(w + ".resolution", "must be in [2, 4096]");
  }
  const HeightGrid grid = heightmap
                              ? readHeightmap(r, r.string(*heightmap, w + ".heightmap"), resolution,
                                              w + ".heightmap", folder)
                              : noiseHeightGrid(resolution, readNoise(r, *noise, w + ".noise"));
  if (grid.width < 2 || grid.depth < 2) r.fail(w + ".heightmap", "needs at least 2x2 pixels");
  if (std::size_t(grid.width) * std::size_t(grid.depth) > (std::size_t(1) << 24))
    r.fail(w + ".resolution", "more than 2^24 samples: give a smaller resolution");
  return makeTerrainMesh(grid, shape);
}

}  // namespace kdtrace::jsonscene
