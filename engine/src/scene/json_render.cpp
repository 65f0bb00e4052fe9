#include "kdtrace/progressive.h"
#include "kdtrace/render.h"
#include "kdtrace/setting_names.h"
#include "scene/json_parts.h"

namespace kdtrace::jsonscene {

RenderHints readRenderHints(const Reader& r, const json& j) {
  const std::string w = "render";
  r.keys(j, w, {"spp", "aa", "aa_threshold", "max_depth"});
  RenderHints h;
  if (const json* v = find(j, "spp")) {
    h.spp = r.integer(*v, w + ".spp");
    if (*h.spp < 1 || *h.spp > kMaxSamplesPerPixel)
      r.fail(w + ".spp", "must be in [1, " + std::to_string(kMaxSamplesPerPixel) + "], got " +
                             std::to_string(*h.spp));
  }
  if (const json* v = find(j, "aa")) {
    h.aa = r.string(*v, w + ".aa");
    if (!aaPatternNames().contains(*h.aa))
      r.fail(w + ".aa",
             "unknown pattern \"" + *h.aa + "\" (grid, jitter, random, sobol, adaptive)");
  }
  if (const json* v = find(j, "aa_threshold")) {
    h.aaThreshold = r.number(*v, w + ".aa_threshold");
    if (!(*h.aaThreshold >= 0.0f && *h.aaThreshold <= 1.0f))
      r.fail(w + ".aa_threshold", "must be in [0, 1]");
  }
  if (const json* v = find(j, "max_depth")) {
    h.maxDepth = r.integer(*v, w + ".max_depth");
    if (*h.maxDepth < 0 || *h.maxDepth > kMaxRecursionDepth)
      r.fail(w + ".max_depth", "must be in [0, " + std::to_string(kMaxRecursionDepth) + "], got " +
                                   std::to_string(*h.maxDepth));
  }
  return h;
}

}  // namespace kdtrace::jsonscene
