#include "gl/gpu_mesh.h"

#include <cstddef>

#include "gl/phong_shader.h"

namespace kdtrace::ui {
namespace {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec4 tangent;  ///< Mesh::tangents, or zero (then no normal map reads it)
};

/// Interleaved vertices and indices. A mesh without normals is split into separate triangles with
/// their face normal, which is what the tracer shades such a mesh with.
void flatten(const Mesh& mesh, std::vector<Vertex>& vertices, std::vector<GLuint>& indices) {
  auto uv = [&](std::size_t i) { return mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[i]; };
  auto tangent = [&](std::size_t i) {
    return mesh.tangents.empty() ? glm::vec4(0.0f) : mesh.tangents[i];
  };
  if (!mesh.normals.empty()) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
      vertices.push_back({mesh.positions[i], mesh.normals[i], uv(i), tangent(i)});
    for (const glm::uvec3& t : mesh.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
    return;
  }
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 n = glm::normalize(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                                  mesh.positions[t.z] - mesh.positions[t.x]));
    for (unsigned v : {t.x, t.y, t.z}) {
      indices.push_back(GLuint(vertices.size()));
      vertices.push_back({mesh.positions[v], n, uv(v), tangent(v)});
    }
  }
}

// The per-instance attributes read the placements as tightly packed floats.
static_assert(sizeof(glm::mat3) == 9 * sizeof(float) && sizeof(Placement) == 26 * sizeof(float));

GLuint buffer(GLenum target, std::size_t bytes, const void* data) {
  GLuint id = 0;
  glGenBuffers(1, &id);
  glBindBuffer(target, id);
  glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  return id;
}

void attribute(GLuint location, GLint size, GLsizei stride, std::size_t offset) {
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
}

}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh, const std::vector<Placement>& placements)
    : copies_(GLsizei(placements.size())), material_(mesh.material) {
  std::vector<Vertex> vertices;
  std::vector<GLuint> indices;
  flatten(mesh, vertices, indices);
  indexCount_ = GLsizei(indices.size());
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  vertices_ = buffer(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data());
  indices_ = buffer(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(GLuint), indices.data());
  attribute(kAttribPosition, 3, sizeof(Vertex), offsetof(Vertex, position));
  attribute(kAttribNormal, 3, sizeof(Vertex), offsetof(Vertex, normal));
  attribute(kAttribUv, 2, sizeof(Vertex), offsetof(Vertex, uv));
  attribute(kAttribTangent, 4, sizeof(Vertex), offsetof(Vertex, tangent));
  placements_ = buffer(GL_ARRAY_BUFFER, placements.size() * sizeof(Placement), placements.data());
  for (GLuint l = kAttribObjectToWorld; l <= kAttribWinding; ++l) {
    glEnableVertexAttribArray(l);
    glVertexAttribDivisor(l, 1);
  }
  pointPlacements(0);
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
  const GLuint buffers[] = {vertices_, indices_, placements_};
  glDeleteBuffers(3, buffers);
  glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::pointPlacements(std::size_t first) const {
  // A mat4 attribute takes four consecutive locations (one column each), a mat3 three.
  const std::size_t base = first * sizeof(Placement);
  const auto at = [&](GLuint location, GLint size, std::size_t offset) {
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Placement),
                          reinterpret_cast<const void*>(base + offset));
  };
  glBindBuffer(GL_ARRAY_BUFFER, placements_);
  for (GLuint c = 0; c < 4; ++c)
    at(kAttribObjectToWorld + c, 4, offsetof(Placement, objectToWorld) + c * sizeof(glm::vec4));
  for (GLuint c = 0; c < 3; ++c)
    at(kAttribNormalMatrix + c, 3, offsetof(Placement, normalMatrix) + c * sizeof(glm::vec3));
  at(kAttribWinding, 1, offsetof(Placement, winding));
}

void GpuMesh::draw(CopyDraw mode) const {
  if (copies_ == 0 || indexCount_ == 0) return;
  glBindVertexArray(vao_);
  if (mode == CopyDraw::Instanced) {
    glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr, copies_);
  } else {
    for (GLsizei i = 0; i < copies_; ++i) {
      pointPlacements(std::size_t(i));
      glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr, 1);
    }
    pointPlacements(0);
  }
  glBindVertexArray(0);
}

}  // namespace kdtrace::ui
