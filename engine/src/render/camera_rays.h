// Primary-ray generation for the pinhole camera. The viewer's OpenGL projection must match it:
// it is glm::lookAt(position, lookAt, up) with glm::perspective(radians(fovY), width / height,
// ...).
//
// Convention: fovY is the full vertical field of view; aspect = width / height; image-plane
// coordinates (px, py) run over [0, width] × [0, height] with py = 0 at the TOP edge, so the centre
// of pixel (x, y) is (x + 0.5, y + 0.5). Directions are unit length, so a hit's t is a distance.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/scene.h"
#include "kdtree/geometry.h"

namespace kdtrace {

struct CameraFrame {
  glm::vec3 origin;
  glm::vec3 forward, right, up;  ///< orthonormal, right = forward × up
  float tanHalfFovY = 0.0f;
  float aspect = 1.0f;
  int width = 0, height = 0;
};

/// Throws InputError("camera", ...) when the camera has no defined orientation (lookAt at the
/// position, up parallel to the view direction) or fovY is outside (0, 180).
CameraFrame makeCameraFrame(const Camera& camera, int width, int height);

/// The unit direction through image-plane point (px, py).
glm::vec3 cameraDirection(const CameraFrame& frame, float px, float py);

inline kdt::Ray cameraRay(const CameraFrame& frame, float px, float py) {
  const glm::vec3 d = cameraDirection(frame, px, py);
  return {{frame.origin.x, frame.origin.y, frame.origin.z}, {d.x, d.y, d.z}};
}

}  // namespace kdtrace
