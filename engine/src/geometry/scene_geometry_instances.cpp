// SceneGeometry's two-level part: the bottom-level structures per distinct instanced mesh range,
// the instances' maps and boxes, and the way back from an instanced triangle id to its surface
// (docs/instancing.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "geometry/instanced_accelerator.h"
#include "geometry/vector_helpers.h"
#include "kdtrace/error.h"
#include "kdtrace/scene_bounds.h"
#include "kdtrace/scene_geometry.h"

namespace kdtrace {
namespace {

/// Instance `instance`'s map with the origin taken off its translation, in double.
void localMap(const Instance& instance, glm::vec3 origin, glm::dmat3& linear,
              glm::dvec3& translation) {
  linear = glm::dmat3(glm::mat3(instance.objectToWorld));
  translation = glm::dvec3(glm::vec3(instance.objectToWorld[3])) - glm::dvec3(origin);
}

/// The inverse map, computed in double and rounded once per coefficient.
Affine3x4 worldToObject(const glm::dmat3& linear, glm::dvec3 translation) {
  const glm::dmat3 inv = glm::inverse(linear);
  const glm::dvec3 c = -(inv * translation);
  Affine3x4 a;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) a.m[r][k] = float(inv[k][r]);  // glm is column-major
    a.m[r][3] = float(c[r]);
  }
  return a;
}

/// `box` grown on every side by 2^-16 of its coordinates' magnitude and extent: far more than the
/// rounding of the corners' transform and of the ray's, so that no point of an instance that a ray
/// reaches lies outside the box the top level tests (docs/instancing.md, "Exactness").
kdt::Aabb padded(const Bounds& box) {
  const glm::vec3 pad =
      std::ldexp(1.0f, -16) * (glm::abs(box.lo) + glm::abs(box.hi) + (box.hi - box.lo));
  const glm::vec3 lo = box.lo - pad, hi = box.hi + pad;
  return {toKdt(lo), toKdt(hi)};
}

}  // namespace

void SceneGeometry::buildInstanced(const AcceleratorOptions& options) {
  const std::string where = scene_.source.empty() ? std::string("scene") : scene_.source.string();
  std::unique_ptr<Accelerator> flat;
  if (!meshOfPrim_.empty()) flat = makeAccelerator(sceneTriangles(scene_, origin_), options);

  // One bottom level per distinct mesh range, over its meshes' object-space triangles.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> prototypeOf;
  std::vector<std::unique_ptr<Accelerator>> prototypes;
  std::vector<Bounds> prototypeBounds;
  std::vector<std::uint32_t> prototypeTriangles;
  std::vector<InstanceLevel> levels;
  std::vector<kdt::Aabb> boxes;
  levels.reserve(scene_.instances.size());
  boxes.reserve(scene_.instances.size());
  std::uint64_t next = meshOfPrim_.size();
  std::size_t bottomTriangles = 0;
  for (const Instance& instance : scene_.instances) {
    const auto key = std::make_pair(instance.firstMesh, instance.meshCount);
    auto [it, added] = prototypeOf.try_emplace(key, std::uint32_t(prototypes.size()));
    if (added) {
      std::vector<kdt::Triangle> triangles;
      Bounds bounds;
      for (std::uint32_t m = instance.firstMesh; m < instance.firstMesh + instance.meshCount; ++m) {
        const Mesh& mesh = scene_.meshes[m];
        firstPrim_[m] = std::uint32_t(triangles.size());
        for (const glm::uvec3& t : mesh.triangles)
          triangles.push_back(
              {toKdt(mesh.positions[t.x]), toKdt(mesh.positions[t.y]), toKdt(mesh.positions[t.z])});
        bounds.extend(meshBounds(mesh));
      }
      prototypeTriangles.push_back(std::uint32_t(triangles.size()));
      bottomTriangles += triangles.size();
      prototypeBounds.push_back(bounds);
      prototypes.push_back(makeAccelerator(std::move(triangles), options));
    }
    glm::dmat3 linear;
    glm::dvec3 translation;
    localMap(instance, origin_, linear, translation);
    InstanceLevel level;
    level.worldToObject = worldToObject(linear, translation);
    level.prototype = it->second;
    level.firstPrim = std::uint32_t(next);
    levels.push_back(level);
    glm::mat4 map{glm::mat3(linear)};
    map[3] = glm::vec4(glm::vec3(translation), 1.0f);
    boxes.push_back(padded(transformedBounds(prototypeBounds[it->second], map)));
    next += prototypeTriangles[it->second];
    // Ids are 32-bit; kdt::kNoHit is the largest.
    if (next >= kdt::kNoHit)
      throw InputError(where, "more than 4294967294 triangles drawn with instances");
  }
  triangleCount_ = std::size_t(next);
  auto accelerator = std::make_unique<InstancedAccelerator>(
      std::move(flat), std::move(prototypes), std::move(levels), std::move(boxes), bottomTriangles);
  instanced_ = accelerator.get();
  accelerator_ = std::move(accelerator);
}

void SceneGeometry::objectToLocal(std::uint32_t instance, glm::mat3& linear,
                                  glm::vec3& translation) const {
  glm::dmat3 a;
  glm::dvec3 b;
  localMap(scene_.instances[instance], origin_, a, b);
  linear = glm::mat3(a);
  translation = glm::vec3(b);
}

std::pair<std::uint32_t, std::uint32_t> SceneGeometry::instancedTriangleOf(
    std::uint32_t instance, std::uint32_t local) const {
  const Instance& in = scene_.instances[instance];
  std::uint32_t mesh = in.firstMesh;
  while (mesh + 1 < in.firstMesh + in.meshCount && firstPrim_[mesh + 1] <= local) ++mesh;
  return {mesh, local - firstPrim_[mesh]};
}

kdt::Triangle SceneGeometry::instancedTriangle(std::uint32_t prim) const {
  if (!instanced_ || prim >= triangleCount_) throw std::out_of_range("triangle id out of range");
  const std::uint32_t i = instanced_->instanceOf(prim);
  const auto [mesh, tri] = instancedTriangleOf(i, prim - instanced_->instances()[i].firstPrim);
  glm::mat3 a;
  glm::vec3 b;
  objectToLocal(i, a, b);
  const Mesh& m = scene_.meshes[mesh];
  const glm::uvec3 t = m.triangles[tri];
  return {toKdt(a * m.positions[t.x] + b), toKdt(a * m.positions[t.y] + b),
          toKdt(a * m.positions[t.z] + b)};
}

SurfaceHit SceneGeometry::instancedSurface(const kdt::Hit& hit) const {
  if (!instanced_ || hit.prim >= triangleCount_)
    throw std::out_of_range("triangle id out of range");
  const std::uint32_t i = instanced_->instanceOf(hit.prim);
  const InstanceLevel& level = instanced_->instances()[i];
  const auto [mesh, tri] = instancedTriangleOf(i, hit.prim - level.firstPrim);
  glm::mat3 a;
  glm::vec3 b;
  objectToLocal(i, a, b);
  // Normals by the inverse transpose, which keeps the object's outward side outward even where the
  // map mirrors and so reverses the triangles' winding; a mirroring map also turns the tangent
  // frame's handedness (Mesh::tangents' convention).
  VertexMap map{glm::mat3(1.0f), a, glm::determinant(a) < 0.0f ? -1.0f : 1.0f};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) map.normals[k][r] = level.worldToObject.m[k][r];
  Attributes at = interpolate(mesh, tri, hit, glm::vec3(0.0f), &map);
  SurfaceHit& s = at.surface;
  s.instance = i;
  const glm::vec3 objectPoint = s.position, objectError = s.pointError;
  s.position = a * objectPoint + b;
  // The error of the map (pbrt-v3 §3.9.4: γ(3)·(|A|·|p| + |b|) + (1 + γ(3))·|A|·e), and the error
  // a ray spawned here picks up when it is mapped back into object space, in world units, so that
  // the offset origin is still off the surface there.
  const glm::mat3 absA(glm::abs(a[0]), glm::abs(a[1]), glm::abs(a[2]));
  const float g3 = kdt::gammaBound(3), g4 = kdt::gammaBound(4);
  glm::vec3 backError(0.0f);
  for (int r = 0; r < 3; ++r) {
    float e = std::fabs(level.worldToObject.m[r][3]);
    for (int k = 0; k < 3; ++k) e += std::fabs(level.worldToObject.m[r][k] * s.position[k]);
    backError[r] = g4 * e;
  }
  s.pointError = g3 * (absA * glm::abs(objectPoint) + glm::abs(b)) +
                 (1.0f + g3) * (absA * objectError) + absA * backError;
  applyNormalMap(at);
  return s;
}

}  // namespace kdtrace
