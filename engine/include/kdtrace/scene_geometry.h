// The scene's triangles flattened into one list for the accelerator, and the way back from a hit
// (a global triangle id) to the mesh, its material and its interpolated attributes.
#pragma once

#include <cstdint>
#include <memory>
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
  std::uint32_t triangle = 0;  ///< index within the mesh
  std::uint32_t prim = 0;      ///< global triangle id (SceneGeometry::triangle)
};

/// Every mesh's triangles in mesh order, each vertex minus `origin`: the list (and so the triangle
/// ids) SceneGeometry builds its accelerator on. With LoadOptions::keepDegenerate, a triangle-only
/// OBJ's i-th face is id i.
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
  std::size_t triangleCount() const { return meshOfPrim_.size(); }
  SurfaceHit surface(const kdt::Hit& hit) const;
  /// The vertices of global triangle `prim`, as the accelerator has them.
  kdt::Triangle triangle(std::uint32_t prim) const;

 private:
  /// The interpolated normal `normal` bent by material `m`'s normal map at `uv` (unit; `fallback`
  /// where the result has no direction).
  glm::vec3 perturbedNormal(const Material& m, glm::vec2 uv, glm::vec3 tangent, float handedness,
                            glm::vec3 normal, glm::vec3 fallback) const;

  const Scene& scene_;
  glm::vec3 origin_{0.0f};
  std::vector<std::uint32_t> meshOfPrim_;  ///< global triangle id -> mesh index
  std::vector<std::uint32_t> firstPrim_;   ///< mesh index -> its first global triangle id
  std::unique_ptr<Accelerator> accelerator_;
};

}  // namespace kdtrace
