// A spot light's angular falloff, shared by the tracer and the OpenGL preview (which gets scale and
// offset as uniforms, so both evaluate the same numbers). The formula is the one the
// KHR_lights_punctual specification gives ("Inner and Outer Cone Angles"):
//   t = clamp(cos θ · scale + offset, 0, 1),  attenuation = t²,
//   scale = 1 / max(0.001, cos(inner) − cos(outer)),  offset = −cos(outer) · scale,
// θ the angle between the spot's axis and the direction from the light to the lit point.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

struct SpotCone {
  float scale = 1.0f, offset = 0.0f;
};

/// The cone of angles `innerDeg` <= `outerDeg` (degrees from the axis).
inline SpotCone spotCone(float innerDeg, float outerDeg) {
  const float cosInner = float(std::cos(double(innerDeg) * (std::numbers::pi / 180.0)));
  const float cosOuter = float(std::cos(double(outerDeg) * (std::numbers::pi / 180.0)));
  const float scale = 1.0f / std::max(0.001f, cosInner - cosOuter);
  return {scale, -cosOuter * scale};
}

inline SpotCone spotCone(const Light& l) {
  return spotCone(l.innerAngle, l.outerAngle);
}

/// The attenuation at cos θ = `cosAxis`: 1 inside the inner cone, 0 outside the outer one, and
/// the smooth square of a linear ramp in cos θ between them.
inline float spotAttenuation(const SpotCone& cone, float cosAxis) {
  const float t = std::clamp(cosAxis * cone.scale + cone.offset, 0.0f, 1.0f);
  return t * t;
}

}  // namespace kdtrace
