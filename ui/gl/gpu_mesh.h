// One mesh on the GPU, uploaded once however many copies of it are drawn: its vertices and
// indices, and a buffer of its placements (mesh_placements.h) that the vertex shader reads per
// instance (glVertexAttribDivisor 1), so that one glDrawElementsInstanced draws every copy.
#pragma once

#include <vector>

#include <epoxy/gl.h>

#include "kdtrace/scene.h"
#include "mesh_placements.h"

namespace kdtrace::ui {

/// How the copies of a mesh are drawn: all in one call (what the viewer does), or one call each
/// (the same pixels; kept to measure what instancing saves).
enum class CopyDraw { Instanced, OneCallPerCopy };

class GpuMesh {
 public:
  /// Needs a current GL context.
  GpuMesh(const Mesh& mesh, const std::vector<Placement>& placements);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  int material() const { return material_; }
  /// Draws every placement with the bound program (gl/phong_shader.h's attribute locations).
  void draw(CopyDraw mode) const;

 private:
  /// Points the per-instance attributes at placement `first` of the buffer.
  void pointPlacements(std::size_t first) const;

  GLuint vao_ = 0, vertices_ = 0, indices_ = 0, placements_ = 0;
  GLsizei indexCount_ = 0, copies_ = 0;
  int material_ = 0;
};

}  // namespace kdtrace::ui
