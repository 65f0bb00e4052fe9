#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace kdtrace::ui {
namespace {

// Keeps the view direction this far (radians) from the up axis, where lookAt is undefined.
constexpr float kPoleMargin = 0.01f;

/// Rodrigues' rotation of v by `angle` radians about the unit axis k.
glm::vec3 rotate(glm::vec3 v, float angle, glm::vec3 k) {
  const float c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
}

}  // namespace

OrbitCamera::OrbitCamera(const Camera& initial) : initial_(initial), current_(initial) {
  initial_.up = glm::normalize(initial_.up);
  current_.up = initial_.up;
}

void OrbitCamera::orbit(float dxPixels, float dyPixels, int viewportHeight) {
  const float perPixel = glm::pi<float>() / float(std::max(viewportHeight, 1));
  const glm::vec3 up = current_.up;
  glm::vec3 offset = current_.position - current_.lookAt;
  offset = rotate(offset, -dxPixels * perPixel, up);

  // Pitch, clamped so the offset never crosses the up axis.
  const float len = glm::length(offset);
  const float angleToUp = std::acos(std::clamp(glm::dot(offset / len, up), -1.0f, 1.0f));
  const float wanted = angleToUp - dyPixels * perPixel;
  const float clamped = std::clamp(wanted, kPoleMargin, glm::pi<float>() - kPoleMargin);
  const glm::vec3 right = glm::cross(up, offset);
  if (glm::length(right) > 1e-12f)
    offset = rotate(offset, clamped - angleToUp, glm::normalize(right));
  current_.position = current_.lookAt + offset;
}

void OrbitCamera::pan(float dxPixels, float dyPixels, int viewportHeight) {
  const glm::vec3 forward = current_.lookAt - current_.position;
  const float distance = glm::length(forward);
  const glm::vec3 w = forward / distance;
  const glm::vec3 right = glm::normalize(glm::cross(w, current_.up));
  const glm::vec3 up = glm::cross(right, w);
  // World units per pixel on the plane through the target, from the vertical field of view.
  const float perPixel = 2.0f * distance * std::tan(glm::radians(current_.fovY) * 0.5f) /
                         float(std::max(viewportHeight, 1));
  const glm::vec3 shift = (-dxPixels * right + dyPixels * up) * perPixel;
  current_.position += shift;
  current_.lookAt += shift;
}

void OrbitCamera::zoom(float steps) {
  const glm::vec3 offset = current_.position - current_.lookAt;
  const float scale = std::pow(0.9f, steps);
  // Never onto the target itself, where the view direction would vanish.
  if (glm::length(offset) * scale < 1e-4f) return;
  current_.position = current_.lookAt + offset * scale;
}

void OrbitCamera::reset() {
  current_ = initial_;
}

Camera OrbitCamera::camera(int width, int height) const {
  Camera c = current_;
  c.width = width;
  c.height = height;
  return c;
}

}  // namespace kdtrace::ui
