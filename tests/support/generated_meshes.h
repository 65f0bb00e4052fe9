// Meshes the tests build themselves, so that the exact oracle and the brute-force agreement tests
// have real shared edges and vertex fans on a fresh clone (no ../shared/assets). Every mesh is
// indexed: neighbouring triangles share vertices by index, so their common edges and vertices are
// bit-identical floats, which the aimed edge/vertex rays (tests/oracle/edge_rays.h) rely on. All
// are closed and consistently wound (normals outward) except the height field, whose border edges
// and vertices are left out of the aimed rays by their manifold and closed-fan rules.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kdtree/geometry.h"

namespace kdtrace::test {

struct IndexedMesh {
  std::string name;
  std::vector<kdt::Vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// The triangle soup, in index order (triangle id i is triangles[i]).
  std::vector<kdt::Triangle> soup() const;
};

/// A regular icosahedron, each face split into 4^levels triangles projected onto the sphere:
/// 20·4^levels triangles, vertex fans of 5 and 6.
IndexedMesh icosphere(int levels, float radius = 1.0f, kdt::Vec3 centre = {0, 0, 0});

/// A tube of radius `tube` around the (p, q) torus knot on a torus of radii 1 and 0.4: a closed,
/// curved, self-winding surface (segments × sides × 2 triangles).
IndexedMesh torusKnot(int p, int q, int segments, int sides, float tube = 0.15f);

/// A latitude-longitude sphere displaced along its radius by a sum of sines of the direction:
/// (rings − 2) × segments × 2 + 2 × segments triangles, pole fans of `segments` triangles.
IndexedMesh displacedSphere(int rings, int segments, float amplitude = 0.08f);

/// A double cone: a rim of `n` vertices on the unit circle joined to an apex above and one below,
/// so each apex is the centre of a closed fan of n slivers (long, thin triangles whose angle at
/// the apex is 2π/n).
IndexedMesh sliverFan(int n, float height = 1.0f);

/// A (cells + 1)² grid of heights over [−1, 1]², two triangles per cell, facing +y; open at the
/// border.
IndexedMesh heightField(int cells, float amplitude = 0.25f);

/// The five meshes above at the sizes the tests use (the displaced sphere has 10^5+ triangles).
std::vector<IndexedMesh> standardMeshes();

}  // namespace kdtrace::test
