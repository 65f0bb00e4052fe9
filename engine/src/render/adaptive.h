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
#include "render/sample_tracer.h"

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

/// Adds sample value c to a pixel's running sum and range.
inline void addSample(FirstPass& f, const glm::vec3& c) {
  f.sum += c;
  f.lo = glm::min(f.lo, c);
  f.hi = glm::max(f.hi, c);
}

/// The first `first` samples of every pixel of [x0, x1) × [y0, y1), row-major, traced as one list
/// by `traceAll(list)` (false: cancelled, and so is this); each pixel's in sample order.
template <typename TraceAllFn>
bool firstPass(int x0, int y0, int x1, int y1, int first, TraceAllFn&& traceAll, SampleList& list,
               std::vector<FirstPass>& block) {
  block.assign(std::size_t(x1 - x0) * std::size_t(y1 - y0), FirstPass{});
  list.clear();
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int s = 0; s < first; ++s) list.add(x, y, s);
  if (!traceAll(list)) return false;
  for (std::size_t i = 0; i < list.samples.size(); ++i) {
    const PixelSample& p = list.samples[i];
    addSample(block[std::size_t(p.y - y0) * (x1 - x0) + (p.x - x0)], list.radiance[i]);
  }
  return true;
}

/// Renders the pixels of `tile` adaptively into `image`. `traceAll(list)` traces a SampleList
/// (false: cancelled). The first pass also covers a one-pixel apron around the tile (inside the
/// image), so the decision for a pixel never depends on the tiling: images are identical for any
/// tile size or thread count, while the apron's first samples are traced once per tile that
/// borders them. The samples go in three lists, the first samples of the block, the probe samples,
/// the remaining ones of the pixels refined in full, so that each list is traced in batches; a
/// pixel's samples are still added in sample order. Returns false if cancelled.
template <typename TraceAllFn>
bool adaptiveTile(const TileRect& tile, int width, int height, const RenderSettings& settings,
                  TraceAllFn&& traceAll, SampleList& list, Image& image) {
  const int first = std::min(settings.spp, kAdaptiveFirstSamples);
  const int x0 = std::max(0, tile.x0 - 1), y0 = std::max(0, tile.y0 - 1);
  const int x1 = std::min(width, tile.x1 + 1), y1 = std::min(height, tile.y1 + 1);
  std::vector<FirstPass> block;
  if (!firstPass(x0, y0, x1, y1, first, traceAll, list, block)) return false;
  const auto at = [&](int x, int y) -> FirstPass& {
    return block[std::size_t(y - y0) * (x1 - x0) + (x - x0)];
  };
  // Which pixels of the tile need more: decided on the first pass alone, before any is refined.
  const int tw = tile.x1 - tile.x0;
  std::vector<Refinement> r(std::size_t(tw) * std::size_t(tile.y1 - tile.y0), Refinement::None);
  const int probe = std::min(settings.spp, 2 * first);
  list.clear();
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) {
      Refinement& ri = r[std::size_t(y - tile.y0) * tw + (x - tile.x0)];
      if (first < settings.spp)
        ri = refinement(block, x1 - x0, y1 - y0, x - x0, y - y0, first, settings.aaThreshold);
      for (int n = first; ri == Refinement::Probe && n < probe; ++n) list.add(x, y, n);
    }
  if (!traceAll(list)) return false;
  for (std::size_t i = 0; i < list.samples.size(); ++i)
    addSample(at(list.samples[i].x, list.samples[i].y), list.radiance[i]);
  list.clear();
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) {
      Refinement& ri = r[std::size_t(y - tile.y0) * tw + (x - tile.x0)];
      const bool probed = ri == Refinement::Probe;
      if (probed && samplesDisagree(at(x, y).lo, at(x, y).hi, settings.aaThreshold))
        ri = Refinement::Full;
      const int from = probed ? probe : first;
      for (int n = from; ri == Refinement::Full && n < settings.spp; ++n) list.add(x, y, n);
    }
  if (!traceAll(list)) return false;
  for (std::size_t i = 0; i < list.samples.size(); ++i)
    at(list.samples[i].x, list.samples[i].y).sum += list.radiance[i];
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) {
      const Refinement ri = r[std::size_t(y - tile.y0) * tw + (x - tile.x0)];
      const int n = ri == Refinement::Full ? settings.spp : ri == Refinement::Probe ? probe : first;
      image.at(x, y) = at(x, y).sum / float(n);  // box filter
    }
  return true;
}

}  // namespace kdtrace
