// Mouse camera control around a target point, producing the kdtrace::Camera both renderers use.
// Orbiting turns about the camera's `up` axis and the horizontal right axis (a turntable, so the
// horizon never rolls); panning moves target and eye together; zooming scales their distance.
#pragma once

#include "kdtrace/scene.h"

namespace kdtrace::ui {

class OrbitCamera {
 public:
  explicit OrbitCamera(const Camera& initial);

  /// Drag by (dx, dy) window pixels: a drag across the whole window height turns by 180 degrees.
  void orbit(float dxPixels, float dyPixels, int viewportHeight);
  /// Drag by (dx, dy) window pixels: the point on the target's plane under the cursor follows it.
  void pan(float dxPixels, float dyPixels, int viewportHeight);
  /// Wheel steps; positive moves closer. Each step scales the distance by 0.9.
  void zoom(float steps);
  /// Back to the camera it was built from.
  void reset();

  /// The current view, sized to the given framebuffer.
  Camera camera(int width, int height) const;

 private:
  Camera initial_;
  Camera current_;
};

}  // namespace kdtrace::ui
