// Mesh clean-up shared by every loader: world-space transform, validation, degenerate-triangle
// removal and smooth normals. Loaders produce raw meshes; these functions make them fit the
// Scene's promise (world space, finite, in-range, unit normals).
#pragma once

#include <cstddef>
#include <string>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace {

/// How a mesh file is put into a scene: its object-to-world transform, and a scene material that
/// replaces the file's own materials (-1: use the file's).
struct MeshImport {
  glm::mat4 transform{1.0f};
  int materialOverride = -1;
  LoadOptions load;
};

/// Positions and tangents by `m` (tangents re-normalised, their handedness flipped by a mirroring
/// `m`), normals by its inverse transpose (re-normalised). Throws InputError naming
/// `where` if `m` is singular or not finite.
void transformMesh(Mesh& mesh, const glm::mat4& m, const std::string& where);

/// Throws InputError naming `where` on a non-finite position/normal/uv, an index out of range, or
/// normals/uvs whose count differs from the positions'.
void validateMesh(const Mesh& mesh, const std::string& where);

/// Zero-area triangles (repeated vertices, collinear, or too small for float): their cross product
/// of edges has zero length.
bool isDegenerate(const Mesh& mesh, const glm::uvec3& tri);

/// Removes degenerate triangles, keeping the order of the rest; returns how many went.
std::size_t dropDegenerateTriangles(Mesh& mesh);

/// Area-weighted vertex normals (each face adds its unnormalised cross product, whose length is
/// twice its area; Max, "Weights for computing vertex normals from facet normals", JGT 1999
/// discusses the alternatives). Vertices on no usable triangle get +Z.
void computeSmoothNormals(Mesh& mesh);

/// The loaders' last step for each mesh: validate, drop degenerates unless options say keep,
/// compute normals if missing, and count both in `stats`.
void finishMesh(Mesh& mesh, const LoadOptions& options, LoadStats& stats, const std::string& where);

}  // namespace kdtrace
