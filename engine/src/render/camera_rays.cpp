#include "render/camera_rays.h"

#include <cmath>

#include "kdtrace/error.h"

namespace kdtrace {

CameraFrame makeCameraFrame(const Camera& camera, int width, int height) {
  const glm::vec3 view = camera.lookAt - camera.position;
  const float viewLength = glm::length(view);
  if (!(viewLength > 0.0f) || !std::isfinite(viewLength))
    throw InputError("camera", "lookAt must differ from position");
  if (!(camera.fovY > 0.0f && camera.fovY < 180.0f))
    throw InputError("camera", "fovY must be in (0, 180) degrees");
  CameraFrame f;
  f.origin = camera.position;
  f.forward = view / viewLength;
  const glm::vec3 right = glm::cross(f.forward, camera.up);
  const float rightLength = glm::length(right);
  if (!(rightLength > 1e-6f * glm::length(camera.up)) || !std::isfinite(rightLength))
    throw InputError("camera", "up must not be parallel to the view direction");
  f.right = right / rightLength;
  f.up = glm::cross(f.right, f.forward);
  f.tanHalfFovY = std::tan(glm::radians(camera.fovY) * 0.5f);
  f.aspect = float(width) / float(height);
  f.width = width;
  f.height = height;
  return f;
}

glm::vec3 cameraDirection(const CameraFrame& f, float px, float py) {
  const float sx = (2.0f * px / float(f.width) - 1.0f) * f.tanHalfFovY * f.aspect;
  const float sy = (1.0f - 2.0f * py / float(f.height)) * f.tanHalfFovY;
  return glm::normalize(f.forward + sx * f.right + sy * f.up);
}

}  // namespace kdtrace
