// Adaptive supersampling after Mitchell, "Generating Antialiased Images at Low Sampling Densities"
// (SIGGRAPH 1987): a few well-spread samples first, and the full budget only where they disagree.
// Whitted (1980) subdivided the pixel where its corner samples differ; Mitchell's contrast test is
// the per-channel refinement criterion used here, on points of one scrambled Sobol sequence so that
// the refined samples fill the gaps the first ones left.
#pragma once

#include <algorithm>
#include <limits>

#include <glm/glm.hpp>

namespace kdtrace {

/// The first samples of an adaptive pixel: the first 4 Sobol points fall one per pixel quadrant.
inline constexpr int kAdaptiveFirstSamples = 4;

/// Mitchell's contrast (max − min) / (max + min), per channel, exceeds `threshold` in any channel.
/// A small floor in the denominator keeps near-black differences (invisible, and tiny in RMSE) from
/// counting as full contrast.
bool samplesDisagree(const glm::vec3& lo, const glm::vec3& hi, float threshold);

/// The box-filtered value of a pixel from `sample(s)` for s = 0, 1, ...: kAdaptiveFirstSamples
/// samples (or spp if fewer), then up to spp where samplesDisagree.
template <typename SampleFn>
glm::vec3 adaptivePixel(int spp, float threshold, SampleFn&& sample) {
  const int first = std::min(spp, kAdaptiveFirstSamples);
  glm::vec3 sum(0.0f), lo(std::numeric_limits<float>::infinity()), hi(-lo);
  for (int s = 0; s < first; ++s) {
    const glm::vec3 c = sample(s);
    sum += c;
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  if (first == spp || !samplesDisagree(lo, hi, threshold)) return sum / float(first);
  for (int s = first; s < spp; ++s) sum += sample(s);
  return sum / float(spp);
}

}  // namespace kdtrace
