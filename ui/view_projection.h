// The OpenGL matrices of a kdtrace::Camera. They reproduce the tracer's pinhole camera (vertical
// fovY, aspect = width/height, basis from position/lookAt/up), so that a rasterised pixel centre
// and the primary ray through the same pixel see the same point.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/scene.h"
#include "kdtrace/scene_bounds.h"

namespace kdtrace::ui {

struct DepthRange {
  float nearPlane = 0.01f;
  float farPlane = 100.0f;
};

glm::mat4 viewMatrix(const Camera& camera);
glm::mat4 projectionMatrix(const Camera& camera, const DepthRange& depth);
/// Near and far planes that enclose the sphere around `world` (the scene's worldBounds, instances
/// included) as seen from the camera; the default range for an empty box.
DepthRange depthRangeFor(const Bounds& world, const Camera& camera);
DepthRange depthRangeFor(const Scene& scene, const Camera& camera);
/// Window coordinates of a world point, in the tracer's convention (y = 0 at the top row, pixel
/// centres at half-integers).
glm::vec2 projectToPixel(const Camera& camera, glm::vec3 world);

}  // namespace kdtrace::ui
