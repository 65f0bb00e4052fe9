// Adaptive supersampling after Mitchell, "Generating Antialiased Images at Low Sampling Densities"
// (SIGGRAPH 1987): a few well-spread samples per pixel first, and the full budget only where they
// disagree. Mitchell's per-channel contrast is the test; like Whitted (1980), who compared the
// corner samples a pixel shares with its neighbours, a pixel is refined too when its first-pass
// value differs from a neighbour's, which catches thin features that fell between its own first
// samples but were hit next door. The samples are points of one scrambled Sobol sequence, so the
// refining samples fill the gaps the first ones left.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/render.h"

namespace kdtrace {

/// The first samples of an adaptive pixel: the first 4 Sobol points fall one per pixel quadrant.
inline constexpr int kAdaptiveFirstSamples = 4;

/// Mitchell's contrast (max − min) / (max + min), per channel, exceeds `threshold` in any channel.
/// A small floor in the denominator keeps near-black differences (invisible, and tiny in RMSE) from
/// counting as full contrast.
bool samplesDisagree(const glm::vec3& lo, const glm::vec3& hi, float threshold);

/// The first pass of one pixel: the sum and the channel-wise range of its first samples.
struct FirstPass {
  glm::vec3 sum{0.0f};
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
};

enum class Refinement {
  None,   ///< the first samples and the neighbours agree: keep the first samples
  Probe,  ///< only a neighbour disagrees: take as many samples again, then decide
  Full,   ///< the pixel's own samples disagree: take the full spp
};

/// What the pixel at (cx, cy) of the first passes `block` (row-major, `cols` × `rows`) needs: Full
/// if its own samples disagree; Probe if its mean and a 4-neighbour's do (a thin feature may have
/// slipped between its samples); None otherwise.
Refinement refinement(const std::vector<FirstPass>& block, int cols, int rows, int cx, int cy,
                      int firstSamples, float threshold);

/// The first `first` samples of every pixel of [x0, x1) × [y0, y1), row-major; false if cancelled.
template <typename SampleFn, typename CancelFn>
bool firstPass(int x0, int y0, int x1, int y1, int first, SampleFn&& sample, CancelFn&& cancelled,
               std::vector<FirstPass>& block) {
  block.assign(std::size_t(x1 - x0) * std::size_t(y1 - y0), FirstPass{});
  for (int y = y0; y < y1; ++y) {
    if (cancelled()) return false;
    for (int x = x0; x < x1; ++x) {
      FirstPass& f = block[std::size_t(y - y0) * (x1 - x0) + (x - x0)];
      for (int s = 0; s < first; ++s) {
        const glm::vec3 c = sample(x, y, s);
        f.sum += c;
        f.lo = glm::min(f.lo, c);
        f.hi = glm::max(f.hi, c);
      }
    }
  }
  return true;
}

/// Renders the pixels of `tile` adaptively into `image`. `sample(x, y, s)` traces sample s of pixel
/// (x, y). The first pass also covers a one-pixel apron around the tile (inside the image), so the
/// decision for a pixel never depends on the tiling: images are identical for any tile size or
/// thread count, while the apron's first samples are traced once per tile that borders them.
/// Returns false if `cancelled()` stopped it.
template <typename SampleFn, typename CancelFn>
bool adaptiveTile(const TileRect& tile, int width, int height, const RenderSettings& settings,
                  SampleFn&& sample, CancelFn&& cancelled, Image& image) {
  const int first = std::min(settings.spp, kAdaptiveFirstSamples);
  const int x0 = std::max(0, tile.x0 - 1), y0 = std::max(0, tile.y0 - 1);
  const int x1 = std::min(width, tile.x1 + 1), y1 = std::min(height, tile.y1 + 1);
  std::vector<FirstPass> block;
  if (!firstPass(x0, y0, x1, y1, first, sample, cancelled, block)) return false;
  for (int y = tile.y0; y < tile.y1; ++y) {
    if (cancelled()) return false;
    for (int x = tile.x0; x < tile.x1; ++x) {
      FirstPass f = block[std::size_t(y - y0) * (x1 - x0) + (x - x0)];
      int n = first;
      Refinement r = first < settings.spp ? refinement(block, x1 - x0, y1 - y0, x - x0, y - y0,
                                                       first, settings.aaThreshold)
                                          : Refinement::None;
      if (r == Refinement::Probe) {
        for (const int probe = std::min(settings.spp, 2 * first); n < probe; ++n) {
          const glm::vec3 c = sample(x, y, n);
          f.sum += c;
          f.lo = glm::min(f.lo, c);
          f.hi = glm::max(f.hi, c);
        }
        if (samplesDisagree(f.lo, f.hi, settings.aaThreshold)) r = Refinement::Full;
      }
      if (r == Refinement::Full)
        for (; n < settings.spp; ++n) f.sum += sample(x, y, n);
      image.at(x, y) = f.sum / float(n);  // box filter
    }
  }
  return true;
}

}  // namespace kdtrace
