// A "scatter" object's settings (docs/scene-format.md, "scatter"); json_objects.cpp places them.
#include "scene/json_parts.h"

namespace kdtrace::jsonscene {

ScatterObject readScatter(const Reader& r, const json& j, const std::string& w) {
  r.keys(j, w, {"of", "on", "count", "seed", "rotate", "scale", "max_slope"});
  ScatterObject s;
  s.of = r.string(r.required(j, "of", w), w + ".of");
  s.on = r.string(r.required(j, "on", w), w + ".on");
  const int count = r.integer(r.required(j, "count", w), w + ".count");
  // A million instances already take 64 MiB of transforms.
  if (count < 1 || count > 1'000'000) r.fail(w + ".count", "must be in [1, 1000000]");
  s.settings.count = std::size_t(count);
  if (const json* v = find(j, "seed")) {
    const int seed = r.integer(*v, w + ".seed");
    if (seed < 0) r.fail(w + ".seed", "must not be negative");
    s.settings.seed = std::uint64_t(seed);
  }
  if (const json* v = find(j, "rotate")) s.settings.rotate = r.boolean(*v, w + ".rotate");
  if (const json* v = find(j, "scale")) {
    const std::string ws = w + ".scale";
    const glm::vec2 range = v->is_number() ? glm::vec2(r.number(*v, ws)) : r.vec<2>(*v, ws);
    if (!(range.x > 0.0f && range.x <= range.y))
      r.fail(ws, "must be a number > 0 or [lo, hi] with 0 < lo <= hi");
    s.settings.scaleLo = range.x;
    s.settings.scaleHi = range.y;
  }
  if (const json* v = find(j, "max_slope")) {
    const float degrees = r.number(*v, w + ".max_slope");
    if (!(degrees >= 0.0f && degrees <= 180.0f))
      r.fail(w + ".max_slope", "must be in [0, 180] degrees");
    s.settings.maxSlopeDegrees = degrees;
  }
  return s;
}

}  // namespace kdtrace::jsonscene
