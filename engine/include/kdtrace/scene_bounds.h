// Where a scene's drawn triangles lie in world space, instances included: for framing a camera,
// choosing the scene-local origin, the viewer's depth range and the top level of instancing.
#pragma once

#include <limits>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// An axis-aligned box; the default one is empty (lo > hi).
struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void extend(glm::vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
};

/// The finite vertices that the mesh's triangles use, in the mesh's own space.
Bounds meshBounds(const Mesh& mesh);

/// The box around the eight corners of `objectBounds` mapped by `objectToWorld`: it holds every
/// point of the object's box, so it holds the object's triangles (not the tightest box under a
/// rotation; pbrt-v3's Transform::operator()(Bounds3f) does the same).
Bounds transformedBounds(const Bounds& objectBounds, const glm::mat4& objectToWorld);

/// The world-space box of everything the scene draws: the non-instanced meshes' used vertices and
/// every instance's transformed box.
Bounds worldBounds(const Scene& scene);

}  // namespace kdtrace
