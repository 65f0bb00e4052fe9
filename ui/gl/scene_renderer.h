// The OpenGL preview of a scene: meshes and textures uploaded once, drawn each frame with the
// current lights, materials and camera (which the panel may have edited). An instanced mesh is
// uploaded once and drawn at all its placements by one instanced draw call (gl/gpu_mesh.h).
#pragma once

#include <memory>
#include <vector>

#include <epoxy/gl.h>

#include "gl/gl_program.h"
#include "gl/gpu_mesh.h"
#include "gl/sky_pass.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_bounds.h"

namespace kdtrace::ui {

/// The parts of a scene the panel edits; the meshes never change.
struct ShadingParams {
  glm::vec3 ambient{0.1f};
  glm::vec3 background{0.0f};
  std::vector<Light> lights;
  std::vector<Material> materials;
};

class SceneRenderer {
 public:
  /// Uploads the meshes and textures of `scene` (a current GL context is needed).
  explicit SceneRenderer(const Scene& scene, CopyDraw copyDraw = CopyDraw::Instanced);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws into the bound framebuffer, whose size is the camera's width × height.
  void draw(const ShadingParams& params, const Camera& camera) const;

 private:
  void setLights(const ShadingParams& params) const;
  void setMaterial(const Material& m) const;
  /// Binds Scene::textures[texture] (none for -1) to texture unit `unit` and sets the shader's
  /// uniforms `has` and `transform` for it.
  void bindMap(int texture, const glm::mat3& uvTransform, int unit, const char* has,
               const char* transform) const;

  GlProgram program_;
  SkyPass sky_;
  CopyDraw copyDraw_;
  Bounds world_;                                  ///< worldBounds of the scene, for the depth range
  std::vector<std::unique_ptr<GpuMesh>> meshes_;  ///< those drawn at least once
  std::vector<GLuint> textures_;
};

}  // namespace kdtrace::ui
