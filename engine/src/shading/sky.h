// What a ray that leaves the scene sees: Scene::sky (a cube map, an equirectangular image or a
// procedural gradient with a sun disc), else Scene::background. The viewer's sky pass
// (ui/gl/sky_shader.h) evaluates the same formulas in GLSL, so both renderers show the same sky.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// Cube-map face (0..5: +X, -X, +Y, -Y, +Z, -Z) and its (s, t) in [0, 1] for a non-zero direction,
/// as OpenGL selects them (OpenGL 4.6 specification, section 8.13, table 8.19): the axis of
/// largest magnitude picks the face, ties going to X, then Y.
int cubeFace(glm::vec3 dir, glm::vec2& st);

/// (u, v) of an equirectangular (latitude-longitude) image: u = 0.5 + atan2(x, -z) / 2π, so -Z is
/// the centre column and u grows towards +X; v = 0.5 + asin(y) / π, so v = 1 (the top row) is +Y.
glm::vec2 equirectUv(glm::vec3 dir);

/// Radiance seen along unit direction `dir` from inside the scene.
glm::vec3 skyRadiance(const Sky& sky, glm::vec3 background, glm::vec3 dir);

}  // namespace kdtrace
