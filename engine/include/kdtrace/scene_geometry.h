// The scene's triangles flattened into one list for the accelerator, and the way back from a hit
// (a global triangle id) to the mesh, its material and its interpolated attributes.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/accelerator.h"
#include "kdtrace/scene.h"

namespace kdtrace {

/// What the shader needs to know about a hit.
struct SurfaceHit {
  glm::vec3 position;         ///< from the barycentrics, not org + t·dir (smaller error)
  glm::vec3 geometricNormal;  ///< unit, from the triangle's winding (v1-v0)×(v2-v0)
  /// Unit: vertex normals interpolated with (u, v), geometric if none; bent by the material's
  /// normal map if it has one. The geometric normal alone decides sides and ray offsets.
  glm::vec3 shadingNormal;
  glm::vec2 uv{0.0f};  ///< texture coordinates (0 when the mesh has none)
  /// Per-component bound on the rounding error of `position`, γ(7)·Σ|b_i·p_i| ("Physically Based
  /// Rendering" 3rd ed. §3.9): what the secondary-ray offset (render/ray_offset.h) moves past.
  glm::vec3 pointError{0.0f};
  const Material* material = nullptr;
  std::uint32_t mesh = 0;
  std::uint32_t triangle = 0;              ///< index within the mesh
  std::uint32_t prim = 0;                  ///< global triangle id (SceneGeometry::triangle)
  std::uint32_t instance = kNotInstanced;  ///< index into Scene::instances, if instanced

  static constexpr std::uint32_t kNotInstanced = 0xFFFFFFFFu;
};

class InstancedAccelerator;

/// Every non-instanced mesh's triangles in mesh order, each vertex minus `origin`: the list (and so
/// the triangle ids) SceneGeometry builds its accelerator on, or with instances its flat part. With
/// LoadOptions::keepDegenerate, a triangle-only OBJ's i-th face is id i.
std::vector<kdt::Triangle> sceneTriangles(const Scene& scene, glm::vec3 origin = glm::vec3(0.0f));

/// Where the geometry's coordinates are measured from. SceneLocal: from an origin near the scene's
/// centre (sceneOrigin), so that a scene far from the world origin is traced with the precision it
/// has at the origin (docs/exactness.md, "Scene-local coordinates"). World: as given, for callers
/// whose rays are in world coordinates (`kdtrace rays`, tests of the offsets at large magnitudes).
enum class Coordinates { SceneLocal, World };

/// The origin SceneGeometry measures from: per axis 0 where the scene's bounds centre is within the
/// scene's extent of 0 (nothing to gain), else the centre rounded to a multiple of the smallest
/// power of two at least the extent, so that the origin has few significant bits and a scene
/// translated by a multiple of that power gets exactly the same local coordinates.
glm::vec3 sceneOrigin(const Scene& scene);

class SceneGeometry {
 public:
  /// Keeps a reference to `scene`, which must outlive this object and not change its meshes.
  SceneGeometry(const Scene& scene, const AcceleratorOptions& options = {},
                Coordinates coordinates = Coordinates::SceneLocal);

  /// What positions of this geometry (the accelerator's triangles, SurfaceHit::position, rays) are
  /// measured from, in world coordinates; toLocal takes a world point there.
  glm::vec3 origin() const { return origin_; }
  glm::vec3 toLocal(glm::vec3 world) const { return world - origin_; }
  /// The camera with its points in local coordinates.
  Camera toLocal(Camera camera) const;

  const Accelerator& accelerator() const { return *accelerator_; }
  /// Triangles drawn: the ids run over [0, triangleCount()). Without instances, the scene's
  /// triangles in mesh order; with instances the non-instanced ones first, then each instance's
  /// (docs/instancing.md, "Triangle ids").
  std::size_t triangleCount() const { return triangleCount_; }
  SurfaceHit surface(const kdt::Hit& hit) const;
  /// The vertices of global triangle `prim` in local coordinates (an instanced one mapped by its
  /// instance's transform, rounded once per coordinate).
  kdt::Triangle triangle(std::uint32_t prim) const;

 private:
  /// The hit's attributes in the space of `mesh`'s positions minus `shift`, before any normal map;
  /// `interpolated` and `tangent` are what the normal map bends.
  struct Attributes {
    SurfaceHit surface;
    glm::vec3 interpolated;
    glm::vec4 tangent{0.0f};
  };
  /// How an instance maps vertex attributes: normals by `normals` (the inverse transpose of its
  /// map), tangents by `tangents` (the map) with their handedness times `handedness`.
  struct VertexMap {
    glm::mat3 normals, tangents;
    float handedness;
  };
  /// With `map`, the geometric normal, vertex normals and tangents come out mapped (positions and
  /// their error do not).
  Attributes interpolate(std::uint32_t mesh, std::uint32_t triangle, const kdt::Hit& hit,
                         glm::vec3 shift, const VertexMap* map = nullptr) const;
  void applyNormalMap(Attributes& a) const;
  /// The two-level set-up and its lookups (scene_geometry_instances.cpp).
  void buildInstanced(const AcceleratorOptions& options);
  SurfaceHit instancedSurface(const kdt::Hit& hit) const;
  kdt::Triangle instancedTriangle(std::uint32_t prim) const;
  /// Instance i's object-to-local map, in float as the tracer applies it.
  void objectToLocal(std::uint32_t instance, glm::mat3& linear, glm::vec3& translation) const;
  /// The mesh and its triangle that instance `instance`'s triangle `local` is.
  std::pair<std::uint32_t, std::uint32_t> instancedTriangleOf(std::uint32_t instance,
                                                              std::uint32_t local) const;

  /// The interpolated normal `normal` bent by material `m`'s normal map at `uv` (unit; `fallback`
  /// where the result has no direction).
  glm::vec3 perturbedNormal(const Material& m, glm::vec2 uv, glm::vec3 tangent, float handedness,
                            glm::vec3 normal, glm::vec3 fallback) const;

  const Scene& scene_;
  glm::vec3 origin_{0.0f};
  std::vector<std::uint32_t> meshOfPrim_;  ///< global triangle id -> mesh index
  /// mesh index -> its first global triangle id; for an instanced mesh, its first id within its
  /// mesh range
  std::vector<std::uint32_t> firstPrim_;
  std::size_t triangleCount_ = 0;
  std::unique_ptr<Accelerator> accelerator_;
  const InstancedAccelerator* instanced_ = nullptr;  ///< accelerator_, when the scene has instances
};

}  // namespace kdtrace
