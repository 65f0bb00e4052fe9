#include "scene/terrain.h"

#include <algorithm>
#include <cmath>

namespace kdtrace {

Mesh makeTerrainMesh(const HeightGrid& g, const TerrainShape& shape) {
  Mesh mesh;
  mesh.name = "terrain";
  const int w = g.width, d = g.depth;
  const float dx = shape.size.x / float(w - 1), dz = shape.size.y / float(d - 1);
  mesh.positions.reserve(std::size_t(w) * std::size_t(d));
  for (int z = 0; z < d; ++z)
    for (int x = 0; x < w; ++x) {
      mesh.positions.push_back({float(x) * dx - 0.5f * shape.size.x, shape.height * g.at(x, z),
                                float(z) * dz - 0.5f * shape.size.y});
      // Central differences of the height, one-sided at the border.
      const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, w - 1);
      const int z0 = std::max(z - 1, 0), z1 = std::min(z + 1, d - 1);
      const float dhdx = shape.height * (g.at(x1, z) - g.at(x0, z)) / (float(x1 - x0) * dx);
      const float dhdz = shape.height * (g.at(x, z1) - g.at(x, z0)) / (float(z1 - z0) * dz);
      mesh.normals.push_back(glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz)));
      mesh.uvs.push_back({shape.uvRepeat * float(x) / float(w - 1),
                          shape.uvRepeat * (1.0f - float(z) / float(d - 1))});
    }
  const auto v = [w](int x, int z) { return unsigned(z * w + x); };
  for (int z = 0; z + 1 < d; ++z)
    for (int x = 0; x + 1 < w; ++x) {
      mesh.triangles.push_back({v(x, z), v(x, z + 1), v(x + 1, z)});
      mesh.triangles.push_back({v(x + 1, z), v(x, z + 1), v(x + 1, z + 1)});
    }
  return mesh;
}

namespace {

/// Inverse of the sRGB decoding (IEC 61966-2-1).
float srgbEncode(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// Bilinear lookup at continuous texel coordinates of a float grid (clamped to its border).
float lerpGrid(const std::vector<float>& v, int w, int h, float fx, float fy) {
  const int x0 = std::clamp(int(std::floor(fx)), 0, w - 1),
            y0 = std::clamp(int(std::floor(fy)), 0, h - 1);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const float tx = fx - float(x0), ty = fy - float(y0);
  const auto at = [&](int x, int y) { return v[std::size_t(y) * std::size_t(w) + x]; };
  return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x1, y0)) +
         ty * ((1 - tx) * at(x0, y1) + tx * at(x1, y1));
}

}  // namespace

HeightGrid heightGridFromImage(const Texture& image, int resolution, bool encoded) {
  const int w = image.width, h = image.height;
  std::vector<float> grey(image.texels.size());
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const glm::vec3 c = image.texels[i];
    grey[i] = encoded ? (srgbEncode(c.r) + srgbEncode(c.g) + srgbEncode(c.b)) / 3.0f
                      : (c.r + c.g + c.b) / 3.0f;
  }
  HeightGrid g;
  if (resolution <= 0) {
    g.width = w;
    g.depth = h;
  } else {
    const float longer = float(std::max(w, h));
    g.width = std::max(2, int(std::lround(float(resolution) * float(w) / longer)));
    g.depth = std::max(2, int(std::lround(float(resolution) * float(h) / longer)));
  }
  g.heights.resize(std::size_t(g.width) * std::size_t(g.depth));
  // Grid corners land on the corner texels' centres, so a grid of the image's size is exact.
  const float sx = g.width > 1 ? float(w - 1) / float(g.width - 1) : 0.0f;
  const float sy = g.depth > 1 ? float(h - 1) / float(g.depth - 1) : 0.0f;
  for (int z = 0; z < g.depth; ++z)
    for (int x = 0; x < g.width; ++x)
      g.heights[std::size_t(z) * std::size_t(g.width) + x] =
          lerpGrid(grey, w, h, float(x) * sx, float(z) * sy);
  return g;
}

namespace {

/// A well-mixed 32-bit hash of a lattice point (the finaliser of MurmurHash3, applied twice).
std::uint32_t hash(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  std::uint32_t h = seed ^ (std::uint32_t(x) * 0x9E3779B1u) ^ (std::uint32_t(y) * 0x85EBCA77u);
  for (int i = 0; i < 2; ++i) {
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    h *= 0xC2B2AE35u;
    h ^= h >> 16;
  }
  return h;
}

float lattice(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  return float(hash(x, y, seed) >> 8) / float(1u << 24);
}

/// Perlin's quintic fade 6t^5 - 15t^4 + 10t^3 ("Improving Noise", SIGGRAPH 2002): C2 continuous.
float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

float valueNoise(float x, float y, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int32_t(fx), iy = std::int32_t(fy);
  const float tx = fade(x - fx), ty = fade(y - fy);
  const float a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
  const float c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
  return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
}

}  // namespace

HeightGrid noiseHeightGrid(int resolution, const NoiseParams& p) {
  HeightGrid g;
  g.width = g.depth = std::max(2, resolution);
  g.heights.resize(std::size_t(g.width) * std::size_t(g.depth));
  for (int z = 0; z < g.depth; ++z)
    for (int x = 0; x < g.width; ++x) {
      const float u = float(x) / float(g.width - 1), v = float(z) / float(g.depth - 1);
      float sum = 0.0f, amplitude = 1.0f, frequency = p.frequency;
      for (int o = 0; o < p.octaves; ++o) {
        // Each octave has its own seed so that the lattices do not line up.
        sum += amplitude *
               valueNoise(u * frequency, v * frequency, p.seed + 0x68E31DA4u * unsigned(o));
        amplitude *= p.persistence;
        frequency *= 2.0f;
      }
      g.heights[std::size_t(z) * std::size_t(g.width) + x] = sum;
    }
  const auto [lo, hi] = std::minmax_element(g.heights.begin(), g.heights.end());
  const float min = *lo, range = *hi - *lo;
  for (int z = 0; z < g.depth; ++z)
    for (int x = 0; x < g.width; ++x) {
      float& h = g.heights[std::size_t(z) * std::size_t(g.width) + x];
      h = range > 0.0f ? (h - min) / range : 0.0f;
      if (p.flatCentre > 0.0f) {
        const float r = std::hypot(2.0f * float(x) / float(g.width - 1) - 1.0f,
                                   2.0f * float(z) / float(g.depth - 1) - 1.0f);
        const float t = std::clamp((r - p.flatCentre) / (0.5f * p.flatCentre), 0.0f, 1.0f);
        h *= t * t * (3.0f - 2.0f * t);
      }
    }
  return g;
}

}  // namespace kdtrace
