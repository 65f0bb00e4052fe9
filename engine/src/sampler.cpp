#include "sampler.h"

#include <cmath>

namespace kdtrace {

float counterUniform(std::uint64_t seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample,
                     std::uint32_t dimension) {
  // Chain the hash over the counter's words: each step is a bijection mixed with a distinct odd
  // constant, so different counters give independent-looking words.
  std::uint64_t h = mix64(seed + 0x9E3779B97F4A7C15ull);
  h = mix64(h ^ ((std::uint64_t(x) << 32) | y));
  h = mix64(h ^ ((std::uint64_t(sample) << 32) | dimension));
  return float(h >> 40) * 0x1.0p-24f;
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

}  // namespace kdtrace
