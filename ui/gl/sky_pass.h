// The scene's sky (Scene::sky) drawn behind the meshes: one full-screen triangle that evaluates
// the tracer's sky lookup per pixel (gl/sky_shader.h). Nothing is drawn for Sky::Type::None,
// where the clear colour (the background) stays.
#pragma once

#include <epoxy/gl.h>

#include "gl/gl_program.h"
#include "kdtrace/scene.h"

namespace kdtrace::ui {

class SkyPass {
 public:
  /// Uploads the sky's images (a current GL context is needed).
  explicit SkyPass(const Sky& sky);
  ~SkyPass();
  SkyPass(const SkyPass&) = delete;
  SkyPass& operator=(const SkyPass&) = delete;

  /// Fills the bound framebuffer (camera.width × camera.height) with the sky; no depth written.
  void draw(const Camera& camera) const;

 private:
  Sky sky_;  ///< without its images, which live on the GPU
  GlProgram program_;
  GLuint vao_ = 0, texture_ = 0;
};

}  // namespace kdtrace::ui
