// An object's "transform" (docs/scene-format.md, "transform"): translate · rotate · scale, or an
// affine matrix.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/json_parts.h"

namespace kdtrace::jsonscene {

namespace {

glm::mat4 readRotation(const Reader& r, const json& j, const std::string& w) {
  r.keys(j, w, {"axis", "angle", "euler"});
  if (const json* e = find(j, "euler")) {
    if (find(j, "axis") || find(j, "angle")) r.fail(w, "give either euler or axis + angle");
    // Degrees about X, then Y, then Z (each about the fixed world axes).
    const glm::vec3 deg = r.vec<3>(*e, w + ".euler");
    glm::mat4 m(1.0f);
    m = glm::rotate(m, glm::radians(deg.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(deg.y), glm::vec3(0, 1, 0));
    return glm::rotate(m, glm::radians(deg.x), glm::vec3(1, 0, 0));
  }
  const glm::vec3 axis = r.vec<3>(r.required(j, "axis", w), w + ".axis");
  const float angle = r.number(r.required(j, "angle", w), w + ".angle");
  if (!(glm::length(axis) > 0.0f)) r.fail(w + ".axis", "must not be zero");
  return glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::normalize(axis));
}

/// translate · rotate · scale (scale applied first), or a row-major 4x4 "matrix".
glm::mat4 readTransform(const Reader& r, const json& j, const std::string& w) {
  r.keys(j, w, {"translate", "rotate", "scale", "matrix"});
  if (const json* m = find(j, "matrix")) {
    if (j.size() != 1) r.fail(w, "\"matrix\" cannot be combined with translate/rotate/scale");
    if (!m->is_array() || m->size() != 4) r.fail(w + ".matrix", "expected 4 rows of 4 numbers");
    glm::mat4 out;
    for (int row = 0; row < 4; ++row) {
      const glm::vec4 v = r.vec<4>((*m)[row], w + ".matrix[" + std::to_string(row) + "]");
      for (int col = 0; col < 4; ++col) out[col][row] = v[col];
    }
    if (glm::vec4(out[0][3], out[1][3], out[2][3], out[3][3]) != glm::vec4(0, 0, 0, 1))
      r.fail(w + ".matrix", "last row must be [0, 0, 0, 1] (affine transforms only)");
    return out;
  }
  glm::mat4 out(1.0f);
  if (const json* t = find(j, "translate"))
    out = glm::translate(out, r.vec<3>(*t, w + ".translate"));
  if (const json* rot = find(j, "rotate")) out = out * readRotation(r, *rot, w + ".rotate");
  if (const json* s = find(j, "scale")) {
    const glm::vec3 scale = r.numberOrVec3(*s, w + ".scale");
    if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f)
      r.fail(w + ".scale", "must not be zero");
    out = glm::scale(out, scale);
  }
  return out;
}

}  // namespace

glm::mat4 readCheckedTransform(const Reader& r, const json& j, const std::string& w) {
  const glm::mat4 m = readTransform(r, j, w);
  const float det = glm::determinant(glm::mat3(m));
  if (!(std::fabs(det) > 0.0f) || !std::isfinite(det)) r.fail(w, "transform is singular");
  return m;
}

}  // namespace kdtrace::jsonscene
