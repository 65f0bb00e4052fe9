#include "kdtrace/scene_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/vector_helpers.h"
#include "kdtrace/error.h"
#include "kdtrace/scene_bounds.h"
#include "shading/texture_sampling.h"

namespace kdtrace {
namespace {

std::string sceneName(const Scene& scene) {
  return scene.source.empty() ? std::string("scene") : scene.source.string();
}

/// The tracer indexes meshes, materials and textures without checks, so a scene built in code gets
/// the same guarantees a loaded one has.
void validate(const Scene& scene) {
  const std::string where = sceneName(scene);
  for (const Texture& tex : scene.textures)
    if (tex.width <= 0 || tex.height <= 0 ||
        tex.texels.size() != std::size_t(tex.width) * std::size_t(tex.height))
      throw InputError(where, "texture '" + tex.name + "' has no or inconsistent texels");
  const auto missing = [&](int t) { return t < -1 || t >= int(scene.textures.size()); };
  for (const Material& m : scene.materials)
    if (missing(m.diffuseTexture) || missing(m.normalTexture) || missing(m.emissiveTexture))
      throw InputError(where, "material '" + m.name + "' names a missing texture");
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.material < 0 || mesh.material >= int(scene.materials.size()))
      throw InputError(where, "mesh '" + mesh.name + "' names a missing material");
    const bool mapped = scene.materials[std::size_t(mesh.material)].normalTexture >= 0;
    if ((mapped || !mesh.tangents.empty()) && mesh.tangents.size() != mesh.positions.size())
      throw InputError(where, "mesh '" + mesh.name +
                                  "' has a normal map and not one tangent per "
                                  "position (computeTangents makes them)");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
      throw InputError(where, "mesh '" + mesh.name + "' has normals not one per position");
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
      throw InputError(where, "mesh '" + mesh.name + "' has uvs not one per position");
    for (const glm::uvec3& t : mesh.triangles)
      if (t.x >= mesh.positions.size() || t.y >= mesh.positions.size() ||
          t.z >= mesh.positions.size())
        throw InputError(where, "mesh '" + mesh.name + "' has a vertex index out of range");
  }
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& in = scene.instances[i];
    const std::string what = "instance " + std::to_string(i);
    if (in.meshCount == 0 || std::uint64_t(in.firstMesh) + in.meshCount > scene.meshes.size())
      throw InputError(where, what + " places meshes that do not exist");
    for (std::uint32_t m = in.firstMesh; m < in.firstMesh + in.meshCount; ++m)
      if (!scene.meshes[m].instanced)
        throw InputError(where, what + " places mesh '" + scene.meshes[m].name +
                                    "', which is not marked instanced");
    const glm::mat4& t = in.objectToWorld;
    bool finite = true;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) finite = finite && std::isfinite(t[c][r]);
    if (!finite) throw InputError(where, what + " has a transform that is not finite");
    if (t[0][3] != 0.0f || t[1][3] != 0.0f || t[2][3] != 0.0f || t[3][3] != 1.0f)
      throw InputError(where, what + " has a transform that is not affine");
    const double det = glm::determinant(glm::dmat3(glm::mat3(t)));
    if (!(std::fabs(det) > 0.0) || !std::isfinite(det))
      throw InputError(where, what + " has a singular transform");
  }
}

}  // namespace

glm::vec3 SceneGeometry::perturbedNormal(const Material& m, glm::vec2 uv, glm::vec3 tangent,
                                         float handedness, glm::vec3 normal,
                                         glm::vec3 fallback) const {
  // glTF 2.0, "Materials / normalTexture": n = normalize((2·texel − 1) · (scale, scale, 1)) in
  // the frame (T, B, N), with B = w · cross(N, T) from the interpolated, unnormalised vectors as
  // MikkTSpace's pixel shader does it. A texel encoding (0, 0, 1) gives exactly normalize(N).
  const Texture& map = scene_.textures[std::size_t(m.normalTexture)];
  const glm::vec3 texel = sampleBilinear(map, transformUv(m.normalUvTransform, uv));
  const glm::vec3 c = (2.0f * texel - 1.0f) * glm::vec3(m.normalScale, m.normalScale, 1.0f);
  const glm::vec3 bitangent = handedness * glm::cross(normal, tangent);
  return unitOr(c.x * tangent + c.y * bitangent + c.z * normal, fallback);
}

glm::vec3 sceneOrigin(const Scene& scene) {
  const Bounds bounds = worldBounds(scene);
  if (bounds.empty()) return glm::vec3(0.0f);  // no finite vertex
  const glm::vec3 lo = bounds.lo, hi = bounds.hi;
  // In double: the centre and extent of bounds near the float range must not overflow.
  const glm::dvec3 centre = 0.5 * (glm::dvec3(lo) + glm::dvec3(hi));
  const glm::dvec3 size = glm::dvec3(hi) - glm::dvec3(lo);
  const double extent = std::max({size.x, size.y, size.z, 1e-30});
  const double grid = std::exp2(std::ceil(std::log2(extent)));
  glm::vec3 origin(0.0f);
  for (int i = 0; i < 3; ++i)
    if (std::fabs(centre[i]) > extent) origin[i] = float(std::round(centre[i] / grid) * grid);
  return origin;
}

std::vector<kdt::Triangle> sceneTriangles(const Scene& scene, glm::vec3 origin) {
  std::vector<kdt::Triangle> triangles;
  triangles.reserve(scene.triangleCount());
  for (const Mesh& mesh : scene.meshes)
    if (!mesh.instanced)
      for (const glm::uvec3& t : mesh.triangles)
        triangles.push_back({toKdt(mesh.positions[t.x] - origin),
                             toKdt(mesh.positions[t.y] - origin),
                             toKdt(mesh.positions[t.z] - origin)});
  return triangles;
}

SceneGeometry::SceneGeometry(const Scene& scene, const AcceleratorOptions& options,
                             Coordinates coordinates)
    : scene_(scene) {
  validate(scene);
  if (coordinates == Coordinates::SceneLocal) origin_ = sceneOrigin(scene);
  firstPrim_.resize(scene.meshes.size(), 0);
  for (std::uint32_t m = 0; m < scene.meshes.size(); ++m) {
    if (scene.meshes[m].instanced) continue;
    firstPrim_[m] = std::uint32_t(meshOfPrim_.size());
    meshOfPrim_.insert(meshOfPrim_.end(), scene.meshes[m].triangles.size(), m);
  }
  triangleCount_ = meshOfPrim_.size();
  if (scene.instances.empty())
    accelerator_ = makeAccelerator(sceneTriangles(scene, origin_), options);
  else
    buildInstanced(options);
}

Camera SceneGeometry::toLocal(Camera camera) const {
  camera.position = toLocal(camera.position);
  camera.lookAt = toLocal(camera.lookAt);
  return camera;
}

kdt::Triangle SceneGeometry::triangle(std::uint32_t prim) const {
  if (prim >= meshOfPrim_.size()) return instancedTriangle(prim);
  const Mesh& mesh = scene_.meshes[meshOfPrim_[prim]];
  const glm::uvec3 t = mesh.triangles[prim - firstPrim_[meshOfPrim_[prim]]];
  return {toKdt(toLocal(mesh.positions[t.x])), toKdt(toLocal(mesh.positions[t.y])),
          toKdt(toLocal(mesh.positions[t.z]))};
}

SceneGeometry::Attributes SceneGeometry::interpolate(std::uint32_t meshIndex,
                                                     std::uint32_t triangle, const kdt::Hit& hit,
                                                     glm::vec3 shift, const VertexMap* map) const {
  Attributes a;
  SurfaceHit& s = a.surface;
  s.mesh = meshIndex;
  s.prim = hit.prim;
  s.triangle = triangle;
  const Mesh& mesh = scene_.meshes[meshIndex];
  s.material = &scene_.materials[std::size_t(mesh.material)];
  const glm::uvec3 idx = mesh.triangles[triangle];
  const glm::vec3 p0 = mesh.positions[idx.x] - shift, p1 = mesh.positions[idx.y] - shift,
                  p2 = mesh.positions[idx.z] - shift;
  const float w = 1.0f - hit.u - hit.v;

  s.position = w * p0 + hit.u * p1 + hit.v * p2;
  s.pointError =
      kdt::gammaBound(7) * (glm::abs(w * p0) + glm::abs(hit.u * p1) + glm::abs(hit.v * p2));
  // The tracer only hits non-degenerate triangles, so the cross product has a direction; the
  // fallback keeps a hand-made Hit on a degenerate one from producing NaN.
  s.geometricNormal = unitOr(glm::cross(p1 - p0, p2 - p0), glm::vec3(0.0f, 0.0f, 1.0f));
  if (map)
    s.geometricNormal = unitOr(map->normals * s.geometricNormal, glm::vec3(0.0f, 0.0f, 1.0f));
  s.shadingNormal = s.geometricNormal;
  a.interpolated = s.geometricNormal;
  // Mapped vertex normals and tangents are renormalised per vertex before they are interpolated,
  // as a flattened copy of the mesh has them (transformMesh): under an uneven scale interpolating
  // first and mapping after would bend the shading normal by up to a degree.
  const auto normal = [&](std::uint32_t v) {
    return map ? unitOr(map->normals * mesh.normals[v], mesh.normals[v]) : mesh.normals[v];
  };
  if (!mesh.normals.empty()) {
    a.interpolated = w * normal(idx.x) + hit.u * normal(idx.y) + hit.v * normal(idx.z);
    s.shadingNormal = unitOr(a.interpolated, s.geometricNormal);
  }
  if (!mesh.uvs.empty())
    s.uv = w * mesh.uvs[idx.x] + hit.u * mesh.uvs[idx.y] + hit.v * mesh.uvs[idx.z];
  const auto tangent = [&](std::uint32_t v) {
    const glm::vec4 t = mesh.tangents[v];
    return map ? glm::vec4(unitOr(map->tangents * glm::vec3(t), glm::vec3(t)),
                           t.w * map->handedness)
               : t;
  };
  if (s.material->normalTexture >= 0)
    a.tangent = w * tangent(idx.x) + hit.u * tangent(idx.y) + hit.v * tangent(idx.z);
  return a;
}

void SceneGeometry::applyNormalMap(Attributes& a) const {
  SurfaceHit& s = a.surface;
  if (s.material->normalTexture < 0) return;
  s.shadingNormal =
      perturbedNormal(*s.material, s.uv, glm::vec3(a.tangent), a.tangent.w < 0.0f ? -1.0f : 1.0f,
                      a.interpolated, s.shadingNormal);
}

SurfaceHit SceneGeometry::surface(const kdt::Hit& hit) const {
  if (hit.prim >= meshOfPrim_.size()) return instancedSurface(hit);
  const std::uint32_t mesh = meshOfPrim_[hit.prim];
  Attributes a = interpolate(mesh, hit.prim - firstPrim_[mesh], hit, origin_);
  applyNormalMap(a);
  return a.surface;
}

}  // namespace kdtrace
