// The built-in shapes of a JSON scene's objects (sphere, box, plane) and their parameters.
#include "scene/json_parts.h"
#include "scene/shapes.h"

namespace kdtrace::jsonscene {

Mesh readShape(const Reader& r, const json& j, const std::string& w) {
  const std::string shape = r.string(j["shape"], w + ".shape");
  const auto positive = [&](float v, const std::string& key) {
    if (!(v > 0.0f)) r.fail(w + "." + key, "must be positive");
    return v;
  };
  if (shape == "sphere") {
    r.keys(j, w, {"shape", "name", "material", "transform", "radius", "segments"});
    const json* rad = find(j, "radius");
    const float radius = rad ? positive(r.number(*rad, w + ".radius"), "radius") : 1.0f;
    int segments = 32;
    if (const json* s = find(j, "segments")) segments = r.integer(*s, w + ".segments");
    if (segments < 3 || segments > 4096) r.fail(w + ".segments", "must be in [3, 4096]");
    return makeSphere(radius, segments);
  }
  if (shape == "box") {
    r.keys(j, w, {"shape", "name", "material", "transform", "size"});
    const json* s = find(j, "size");
    const glm::vec3 size = s ? r.numberOrVec3(*s, w + ".size") : glm::vec3(1.0f);
    for (int i = 0; i < 3; ++i) positive(size[i], "size");
    return makeBox(size);
  }
  if (shape == "plane") {
    r.keys(j, w, {"shape", "name", "material", "transform", "size"});
    const json* s = find(j, "size");
    const glm::vec2 size = !s               ? glm::vec2(1.0f)
                           : s->is_number() ? glm::vec2(r.number(*s, w + ".size"))
                                            : r.vec<2>(*s, w + ".size");
    positive(size.x, "size");
    positive(size.y, "size");
    return makePlane(size);
  }
  r.fail(w + ".shape", "unknown shape \"" + shape + "\" (sphere, box, plane)");
}

}  // namespace kdtrace::jsonscene
