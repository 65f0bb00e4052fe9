#include "scene/mesh_utils.h"

#include <cmath>

#include "kdtrace/error.h"

namespace kdtrace {
namespace {

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string vecText(glm::vec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

}  // namespace

void transformMesh(Mesh& mesh, const glm::mat4& m, const std::string& where) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) throw InputError(where, "transform has a non-finite entry");
  const glm::mat3 linear(m);
  const float det = glm::determinant(linear);
  if (!(std::fabs(det) > 0.0f) || !std::isfinite(det))
    throw InputError(where, "transform is singular (determinant " + std::to_string(det) + ")");
  for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
  for (glm::vec3& n : mesh.normals) {
    const glm::vec3 t = normalMatrix * n;
    const float len = glm::length(t);
    n = len > 0.0f ? t / len : t;
  }
  // Tangents are directions along the surface (dP/du), moved by the linear part itself; a
  // mirroring transform also flips cross(normal, tangent), so the handedness w flips with it.
  for (glm::vec4& t : mesh.tangents) {
    const glm::vec3 d = linear * glm::vec3(t);
    const float len = glm::length(d);
    t = glm::vec4(len > 0.0f ? d / len : d, det < 0.0f ? -t.w : t.w);
  }
  // A mirroring transform flips the winding, and with it the geometric normal the shader derives
  // from (v1-v0)x(v2-v0): swap two corners so outward stays outward.
  if (det < 0.0f)
    for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
}

void validateMesh(const Mesh& mesh, const std::string& where) {
  const std::string name = mesh.name.empty() ? "mesh" : "mesh \"" + mesh.name + "\"";
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
    throw InputError(where, name + ": normal count differs from position count");
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
    throw InputError(where, name + ": uv count differs from position count");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!finite(mesh.positions[i]))
      throw InputError(where, name + ": vertex " + std::to_string(i) + " is not finite " +
                                  vecText(mesh.positions[i]));
  for (std::size_t i = 0; i < mesh.normals.size(); ++i)
    if (!finite(mesh.normals[i]))
      throw InputError(where, name + ": normal " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < mesh.uvs.size(); ++i)
    if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y))
      throw InputError(where, name + ": uv " + std::to_string(i) + " is not finite");
  if (!mesh.tangents.empty() && mesh.tangents.size() != mesh.positions.size())
    throw InputError(where, name + ": tangent count differs from position count");
  for (std::size_t i = 0; i < mesh.tangents.size(); ++i)
    if (!finite(glm::vec3(mesh.tangents[i])) || !(glm::length(glm::vec3(mesh.tangents[i])) > 0.0f))
      throw InputError(where, name + ": tangent " + std::to_string(i) + " is not finite or zero");
  const std::size_t n = mesh.positions.size();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const glm::uvec3 t = mesh.triangles[i];
    if (t.x >= n || t.y >= n || t.z >= n)
      throw InputError(where, name + ": triangle " + std::to_string(i) + " has an index out of " +
                                  "range (" + std::to_string(t.x) + ", " + std::to_string(t.y) +
                                  ", " + std::to_string(t.z) + "; " + std::to_string(n) +
                                  " vertices)");
  }
}

bool isDegenerate(const Mesh& mesh, const glm::uvec3& t) {
  if (t.x == t.y || t.y == t.z || t.x == t.z) return true;
  const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
  const glm::vec3 n = glm::cross(b - a, c - a);
  // Not `length(n) > 0`: the squared length can underflow for tiny, valid-looking triangles, and
  // then the intersector cannot hit them either.
  return !(std::fabs(n.x) > 0.0f || std::fabs(n.y) > 0.0f || std::fabs(n.z) > 0.0f) ||
         !std::isfinite(n.x + n.y + n.z);
}

std::size_t dropDegenerateTriangles(Mesh& mesh) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    if (!isDegenerate(mesh, mesh.triangles[i])) mesh.triangles[kept++] = mesh.triangles[i];
  const std::size_t dropped = mesh.triangles.size() - kept;
  mesh.triangles.resize(kept);
  return dropped;
}

void computeSmoothNormals(Mesh& mesh) {
  std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    sum[t.x] += n;
    sum[t.y] += n;
    sum[t.z] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    mesh.normals[i] = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

void finishMesh(Mesh& mesh, const LoadOptions& options, LoadStats& stats,
                const std::string& where) {
  validateMesh(mesh, where);
  if (!options.keepDegenerate) stats.degenerateTrianglesDropped += dropDegenerateTriangles(mesh);
  if (mesh.normals.empty()) {
    computeSmoothNormals(mesh);
    ++stats.normalsComputed;
  }
}

}  // namespace kdtrace
