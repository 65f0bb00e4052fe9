// Terrain meshes: a height field over the XZ plane, from a height-map image or from seeded fractal
// value noise (Perlin, "An Image Synthesizer", SIGGRAPH 1985, sums octaves of band-limited noise;
// value noise on an integer lattice with a quintic fade is the cheapest variant of it).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// Heights in [0, 1] on a grid of width × depth samples, row-major; row 0 is the far (-Z) edge,
/// as the top row of a height-map image seen from above with -Z up.
struct HeightGrid {
  int width = 0, depth = 0;
  std::vector<float> heights;
  float at(int x, int z) const { return heights[std::size_t(z) * std::size_t(width) + x]; }
};

struct TerrainShape {
  glm::vec2 size{10.0f};  ///< extent along X and Z, centred at the origin
  float height = 1.0f;    ///< world height of grid value 1 (value 0 is at y = 0)
  float uvRepeat = 1.0f;  ///< the texture repeats this many times across the terrain
};

/// The grid as a mesh: one vertex per sample at y = height · value, two triangles per cell
/// (normals facing +Y), smooth normals from central differences (one-sided at the border) and UVs
/// with u along +X and v = 1 on the far edge (the top row of a terrain texture). Needs at least
/// 2 × 2 samples.
Mesh makeTerrainMesh(const HeightGrid& grid, const TerrainShape& shape);

/// The image's grey level resampled bilinearly onto `resolution` samples along its longer side
/// (the shorter in proportion, at least 2); resolution <= 0 keeps one sample per pixel.
/// `encoded`: the texels were sRGB-decoded by readTexture and are re-encoded to the stored grey
/// level, which is what a height map holds.
HeightGrid heightGridFromImage(const Texture& image, int resolution, bool encoded);

struct NoiseParams {
  std::uint32_t seed = 1;
  int octaves = 5;
  float frequency = 4.0f;    ///< lattice cells across the terrain at the first octave
  float persistence = 0.5f;  ///< amplitude ratio between octaves (the frequency doubles)
  float flatCentre = 0.0f;   ///< radius (fraction of the half-size) of a flat disc at the centre
};

/// Fractal value noise on resolution × resolution samples, rescaled to [0, 1]; the same seed gives
/// the same grid on every platform (integer hashing, no std random engines). With flatCentre > 0
/// the heights fade to 0 inside that radius (smoothstep over the next half of it).
HeightGrid noiseHeightGrid(int resolution, const NoiseParams& params);

}  // namespace kdtrace
