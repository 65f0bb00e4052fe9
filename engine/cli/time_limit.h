// `kdtrace render --time-limit SECONDS`: progressive passes (kdtrace/progressive.h) until the time
// is spent or the spp is reached; the image holds the passes that finished.
#pragma once

#include <atomic>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"

namespace kdtrace::cli {

/// Throws InputError("--time-limit", ...) unless `seconds` is a positive finite number.
void checkTimeLimit(double seconds);

struct TimedRender {
  RenderResult result;  ///< image of the finished passes; rays and seconds of every pass traced
  int samplesDone = 0;  ///< sample indices per pixel (adaptive: at most this many)
  int passes = 0;       ///< passes that finished
};

/// The first pass always finishes (an image has at least one sample per pixel); later passes are
/// sized from the time per sample so far to fit what is left, and one still running at the limit
/// is dropped. The time counts from the first pass: loading and the accelerator build are not in
/// it. *cancel (Ctrl-C) stops it too, with result.cancelled set.
TimedRender renderForTime(const Scene& scene, const SceneGeometry& geometry,
                          const RenderSettings& settings, double seconds,
                          const std::atomic<bool>* cancel);

}  // namespace kdtrace::cli
