#include "render/sampler.h"

#include <cmath>

namespace kdtrace {

std::uint64_t counterHash(std::uint64_t seed, std::uint32_t x, std::uint32_t y,
                          std::uint32_t sample, std::uint32_t dimension) {
  // Chain the hash over the counter's words: each step is a bijection mixed with a distinct odd
  // constant, so different counters give independent-looking words.
  std::uint64_t h = mix64(seed + 0x9E3779B97F4A7C15ull);
  h = mix64(h ^ ((std::uint64_t(x) << 32) | y));
  return mix64(h ^ ((std::uint64_t(sample) << 32) | dimension));
}

float counterUniform(std::uint64_t seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample,
                     std::uint32_t dimension) {
  return float(counterHash(seed, x, y, sample, dimension) >> 40) * 0x1.0p-24f;
}

namespace {

std::uint32_t reverseBits(std::uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
  return (v >> 16) | (v << 16);
}

/// Burley's (2020) improved Laine–Karras hash. On bit-reversed input each output bit depends only
/// on the bits below it, so on the fraction it permutes each digit as a function of the digits
/// above: a nested uniform (Owen) scramble.
std::uint32_t owenScramble(std::uint32_t v, std::uint32_t seed) {
  std::uint32_t x = reverseBits(v);
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return reverseBits(x);
}

/// Second Sobol dimension: the generator matrix has columns v_k = v_{k-1} ^ (v_{k-1} >> 1).
std::uint32_t sobolDim1(std::uint32_t index) {
  std::uint32_t r = 0;
  for (std::uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) r ^= v;
  return r;
}

float fraction(std::uint32_t bits) {
  return float(bits >> 8) * 0x1.0p-24f;
}

}  // namespace

glm::uvec2 sobolOwen(std::uint32_t index, std::uint32_t seedX, std::uint32_t seedY) {
  // The first dimension's generator matrix is the identity read backwards: van der Corput.
  return {owenScramble(reverseBits(index), seedX), owenScramble(sobolDim1(index), seedY)};
}

StrataLayout strataLayout(int spp) {
  int rows = int(std::sqrt(double(spp)));
  while (rows > 1 && spp % rows != 0) --rows;
  return {spp / rows, rows};
}

glm::vec2 pixelSample(AaPattern pattern, int spp, std::uint64_t seed, int x, int y, int sample) {
  if (spp <= 1) return {0.5f, 0.5f};
  const auto ux = std::uint32_t(x), uy = std::uint32_t(y), us = std::uint32_t(sample);
  if (pattern == AaPattern::Random)
    return {counterUniform(seed, ux, uy, us, 0), counterUniform(seed, ux, uy, us, 1)};
  if (pattern == AaPattern::LowDiscrepancy || pattern == AaPattern::Adaptive) {
    // The scramble seeds use a sample index no pixel reaches (spp <= 65536).
    const std::uint64_t h = counterHash(seed, ux, uy, 0xFFFFFFFFu, 0);
    const glm::uvec2 p = sobolOwen(us, std::uint32_t(h), std::uint32_t(h >> 32));
    return {fraction(p.x), fraction(p.y)};
  }
  const StrataLayout layout = strataLayout(spp);
  const int col = sample % layout.cols, row = sample / layout.cols;
  glm::vec2 inStratum{0.5f, 0.5f};
  if (pattern == AaPattern::Jitter)
    inStratum = {counterUniform(seed, ux, uy, us, 0), counterUniform(seed, ux, uy, us, 1)};
  // (col + u) / cols can round up to exactly 1 for u just below 1; keep the sample in its stratum.
  const float sx = std::fmin((float(col) + inStratum.x) / float(layout.cols),
                             std::nextafter(float(col + 1) / float(layout.cols), 0.0f));
  const float sy = std::fmin((float(row) + inStratum.y) / float(layout.rows),
                             std::nextafter(float(row + 1) / float(layout.rows), 0.0f));
  return {sx, sy};
}

namespace {

float tentInverse(float u) {
  return u < 0.5f ? std::sqrt(2.0f * u) - 1.0f : 1.0f - std::sqrt(2.0f - 2.0f * u);
}

}  // namespace

glm::vec2 tentWarp(glm::vec2 p) {
  return {0.5f + tentInverse(p.x), 0.5f + tentInverse(p.y)};
}

}  // namespace kdtrace
