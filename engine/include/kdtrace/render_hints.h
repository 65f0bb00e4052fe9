// A scene file's suggested render settings (Scene::render) applied under a command line's: what the
// user typed wins, the scene's hint comes next, RenderSettings' default last. One rule for
// `kdtrace`, `kdtrace-mpi` and `kdtrace-view`, so that the same scene renders alike in all three.
#pragma once

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/setting_names.h"

namespace kdtrace {

/// Which of the hinted settings a command line set itself.
struct GivenSettings {
  bool spp = false, aa = false, aaThreshold = false, maxDepth = false;
};

/// The loaders have checked the hints (a known pattern name, values in range).
inline void applyRenderHints(const RenderHints& hints, const GivenSettings& given,
                             RenderSettings& settings) {
  if (hints.spp && !given.spp) settings.spp = *hints.spp;
  if (hints.aa && !given.aa) settings.aa = aaPatternNames().at(*hints.aa);
  if (hints.aaThreshold && !given.aaThreshold) settings.aaThreshold = *hints.aaThreshold;
  if (hints.maxDepth && !given.maxDepth) settings.maxDepth = *hints.maxDepth;
}

}  // namespace kdtrace
