// Anti-aliasing sample positions and the counter-based random numbers behind them.
//
// A random number is a pure function of (seed, pixel x, pixel y, sample index, dimension): a
// stateless hash in the spirit of Salmon et al., "Parallel Random Numbers: As Easy as 1, 2, 3"
// (SC 2011), here the splitmix64 finaliser (Steele, Lea & Flood, OOPSLA 2014) applied to the packed
// counter. No generator state travels between pixels, so an image does not depend on which thread
// renders which tile, or in what order.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "kdtrace/render.h"

namespace kdtrace {

/// The splitmix64 finaliser: a bijection of 64-bit words with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// 64 hashed bits of the counter.
std::uint64_t counterHash(std::uint64_t seed, std::uint32_t x, std::uint32_t y,
                          std::uint32_t sample, std::uint32_t dimension);

/// Uniform in [0, 1) with 24 random bits, from the counter alone.
float counterUniform(std::uint64_t seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample,
                     std::uint32_t dimension);

/// The cols × rows strata of `spp` samples: the factor pair of spp nearest to a square (cols >=
/// rows). A prime spp gets spp × 1 strata, which is exact but elongated.
struct StrataLayout {
  int cols = 1, rows = 1;
};
StrataLayout strataLayout(int spp);

/// Point `index` of the first two Sobol dimensions (Sobol 1967; direction numbers of Joe & Kuo),
/// as 32-bit fractions, each dimension Owen-scrambled (Owen 1995) with its own seed by the hash of
/// Burley, "Practical Hash-based Owen Scrambling" (JCGT 2020). Scrambling keeps the (0,2)-sequence
/// property: every aligned block of 2^m points has one point in each elementary interval of area
/// 2^-m, while different seeds decorrelate pixels.
glm::uvec2 sobolOwen(std::uint32_t index, std::uint32_t seedX, std::uint32_t seedY);

/// Where sample `sample` of pixel (x, y) lies inside the pixel, in [0, 1)². Grid: stratum centres;
/// Jitter: one uniform point per stratum; Random: uniform over the pixel; LowDiscrepancy and
/// Adaptive: point `sample` of the pixel's scrambled Sobol sequence. One sample per pixel is
/// always the pixel centre, whatever the pattern, so 1-spp images are the classic Whitted image.
glm::vec2 pixelSample(AaPattern pattern, int spp, std::uint64_t seed, int x, int y, int sample);

/// Warps a point of [0, 1)² to the pixel-centred tent of radius one pixel, [-0.5, 1.5)², with
/// density (1 − |dx|)(1 − |dy|) about the centre: the inverse of the tent's distribution in each
/// axis. The centre stays the centre.
glm::vec2 tentWarp(glm::vec2 p);

}  // namespace kdtrace
