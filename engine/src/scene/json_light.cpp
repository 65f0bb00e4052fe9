#include <cmath>
#include <string>

#include "scene/json_parts.h"

namespace kdtrace::jsonscene {
namespace {

glm::vec3 readDirection(const Reader& r, const json& j, const std::string& w) {
  const glm::vec3 d = r.vec<3>(r.required(j, "direction", w), w + ".direction");
  if (!(glm::length(d) > 0.0f)) r.fail(w + ".direction", "must not be zero");
  return glm::normalize(d);
}

/// inner_angle (default 0) and outer_angle (default 45), degrees from the axis, as glTF's
/// innerConeAngle / outerConeAngle: 0 <= inner <= outer <= 90.
void readCone(const Reader& r, const json& j, const std::string& w, Light& l) {
  if (const json* v = find(j, "inner_angle")) l.innerAngle = r.number(*v, w + ".inner_angle");
  if (const json* v = find(j, "outer_angle")) l.outerAngle = r.number(*v, w + ".outer_angle");
  for (auto [key, angle] :
       {std::pair{"inner_angle", l.innerAngle}, std::pair{"outer_angle", l.outerAngle}})
    if (!(angle >= 0.0f && angle <= 90.0f))
      r.fail(w + "." + key, "must be in [0, 90] degrees, got " + std::to_string(angle));
  if (l.outerAngle < l.innerAngle)
    r.fail(w + ".outer_angle", "must not be less than inner_angle (" +
                                   std::to_string(l.outerAngle) + " < " +
                                   std::to_string(l.innerAngle) + ")");
}

}  // namespace

Light readLight(const Reader& r, const json& j, const std::string& w) {
  r.keys(j, w,
         {"type", "position", "direction", "intensity", "falloff", "inner_angle", "outer_angle"});
  Light l;
  const std::string type = r.string(r.required(j, "type", w), w + ".type");
  if (type == "point" || type == "spot") {
    l.type = type == "point" ? Light::Type::Point : Light::Type::Spot;
    l.position = r.vec<3>(r.required(j, "position", w), w + ".position");
    if (l.type == Light::Type::Spot) {
      l.direction = readDirection(r, j, w);
      readCone(r, j, w, l);
    } else if (find(j, "direction")) {
      r.fail(w + ".direction", "a point light has no direction");
    }
  } else if (type == "directional") {
    l.type = Light::Type::Directional;
    l.direction = readDirection(r, j, w);
    if (find(j, "position")) r.fail(w + ".position", "a directional light has no position");
  } else {
    r.fail(w + ".type", "unknown light type \"" + type + "\" (point, directional, spot)");
  }
  if (l.type != Light::Type::Spot)
    for (const char* key : {"inner_angle", "outer_angle"})
      if (find(j, key)) r.fail(w + "." + key, "only spot lights have a cone");
  l.intensity = r.colour(r.required(j, "intensity", w), w + ".intensity");
  if (const json* f = find(j, "falloff")) {
    const std::string falloff = r.string(*f, w + ".falloff");
    if (falloff == "inverse_square" && l.type != Light::Type::Directional)
      l.inverseSquare = true;
    else if (falloff != "none")
      r.fail(w + ".falloff",
             "must be \"none\" or (point and spot lights) \"inverse_square\", got \"" + falloff +
                 "\"");
  }
  return l;
}

}  // namespace kdtrace::jsonscene
