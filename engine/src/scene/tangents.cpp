#include "scene/tangents.h"

#include <algorithm>
#include <cmath>

namespace kdtrace {
namespace {

/// Angle at corner `a` of triangle (a, b, c).
float cornerAngle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const float l = glm::length(e1) * glm::length(e2);
  return l > 0.0f ? std::acos(std::clamp(glm::dot(e1, e2) / l, -1.0f, 1.0f)) : 0.0f;
}

/// `v` without its component along unit `n`, normalised; zero when nothing is left.
glm::vec3 inPlane(glm::vec3 v, glm::vec3 n) {
  const glm::vec3 p = v - glm::dot(v, n) * n;
  const float len = glm::length(p);
  return len > 0.0f && std::isfinite(len) ? p / len : glm::vec3(0.0f);
}

/// A unit vector perpendicular to unit `n`.
glm::vec3 anyPerpendicular(glm::vec3 n) {
  const glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(a, n));
}

}  // namespace

void computeTangents(Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> tsum(n, glm::vec3(0.0f)), bsum(n, glm::vec3(0.0f));
  if (mesh.uvs.size() == n && mesh.normals.size() == n) {
    for (const glm::uvec3& t : mesh.triangles) {
      const glm::vec3 p[3] = {mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]};
      const glm::vec2 uv[3] = {mesh.uvs[t.x], mesh.uvs[t.y], mesh.uvs[t.z]};
      const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
      const glm::vec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
      const float det = d1.x * d2.y - d2.x * d1.y;
      if (!(std::fabs(det) > 0.0f)) continue;
      // dP/du and dP/dv of the triangle's affine map from uv to position.
      const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det;
      const glm::vec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
      for (int k = 0; k < 3; ++k) {
        const unsigned v = t[k];
        const float angle = cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
        tsum[v] += angle * inPlane(dpdu, mesh.normals[v]);
        bsum[v] += angle * inPlane(dpdv, mesh.normals[v]);
      }
    }
  }
  mesh.tangents.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 normal = i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0, 0, 1);
    glm::vec3 t = inPlane(tsum[i], normal);
    if (t == glm::vec3(0.0f)) t = anyPerpendicular(normal);
    const float w = glm::dot(glm::cross(normal, t), bsum[i]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[i] = glm::vec4(t, w);
  }
}

void addMissingTangents(Scene& scene) {
  for (Mesh& mesh : scene.meshes) {
    if (!mesh.tangents.empty() || mesh.material < 0 ||
        std::size_t(mesh.material) >= scene.materials.size())
      continue;
    if (scene.materials[std::size_t(mesh.material)].normalTexture >= 0) computeTangents(mesh);
  }
}

}  // namespace kdtrace
