// Progressive rendering: the samples of one render() call traced a pass at a time, each pass adding
// samples to every pixel, so that an image can be shown (or written) after any pass. A pass traces
// the next sample indices of the full-spp render with that render's sample positions and random
// numbers (a pixel's samples depend on (seed, pixel, index, spp) only; docs/sampling.md) and adds
// them to each pixel's running sum in the same order, so the image after the last pass is bit-
// identical to render() with the same settings.
#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include "kdtrace/render.h"

namespace kdtrace {

/// The most samples per pixel render() accepts: where a render with a time limit and no spp stops.
inline constexpr int kMaxSamplesPerPixel = 65536;

struct PassResult {
  int samplesBefore = 0, samplesAfter = 0;  ///< sample indices done before and after the pass
  RayCounts rays;
  double seconds = 0.0;
  bool cancelled = false;  ///< stopped early; the image and counts stay as before the pass
};

/// One image refined pass by pass. Adaptive sampling works in passes too: its first pass takes the
/// first min(spp, 4) samples of every pixel whatever was asked (the refinement decisions need all
/// of them and the neighbours'); later passes add the next indices to the pixels that Mitchell's
/// test refines, so after a pass with index i a pixel holds min(i, its adaptive count) samples.
class ProgressiveRender {
 public:
  using Clock = std::chrono::steady_clock;

  /// Validates like render() (InputError); keeps references to scene and geometry, which must
  /// outlive it and stay unchanged.
  ProgressiveRender(const Scene& scene, const SceneGeometry& geometry,
                    const RenderSettings& settings);
  ~ProgressiveRender();
  ProgressiveRender(const ProgressiveRender&) = delete;
  ProgressiveRender& operator=(const ProgressiveRender&) = delete;

  /// Traces sample indices [samplesDone(), samplesDone() + samples) of every pixel (fewer at the
  /// end, more for an adaptive first pass). control.cancel and `deadline` are polled between rows;
  /// a pass stopped by either is dropped whole. control.target is not used: read image().
  PassResult pass(int samples, const RenderControl& control = {},
                  std::optional<Clock::time_point> deadline = std::nullopt);

  int samplesDone() const;
  int spp() const;
  bool finished() const { return samplesDone() >= spp(); }
  /// Every pixel the mean of its samples so far (the background before the first pass).
  const Image& image() const;
  /// Totals of the completed passes.
  RayCounts rays() const;
  double seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kdtrace
