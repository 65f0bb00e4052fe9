// Small conversions the geometry and shading code share.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "kdtree/geometry.h"

namespace kdtrace {

inline kdt::Vec3 toKdt(glm::vec3 v) {
  return {v.x, v.y, v.z};
}

/// Normalises, or returns `fallback` when the vector has no direction (zero or non-finite length).
inline glm::vec3 unitOr(glm::vec3 v, glm::vec3 fallback) {
  const float len = glm::length(v);
  return (len > 0.0f && std::isfinite(len)) ? v / len : fallback;
}

}  // namespace kdtrace
