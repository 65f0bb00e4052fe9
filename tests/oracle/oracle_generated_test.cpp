// kdtrace's closest hit against CGAL's exact answer on meshes the tests generate
// (tests/support/generated_meshes.h), so that the oracle runs on shared edges and vertex fans on
// every clone. Each mesh gets random rays and exact edge/vertex rays (mesh_check.h); the counts
// are printed. Sizes: 10^5 edge/vertex rays in all (fewer on the sliver fan, whose rays near the
// apex meet hundreds of bounding boxes), about 25 s of CPU time in release over five tests
// (docs/exactness.md, "The oracle on generated meshes").
#include <gtest/gtest.h>

#include <map>

#include "generated_meshes.h"
#include "mesh_check.h"

namespace kdtrace::oracle {
namespace {

/// The generated meshes are what their header says: closed (each directed edge has exactly one
/// reverse twin) except the height field's border, and wound outward (positive volume).
TEST(GeneratedMeshes, AreClosedAndWoundOutwardExceptTheHeightFieldsBorder) {
  for (const test::IndexedMesh& mesh : test::standardMeshes()) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    std::size_t unpaired = 0, repeated = 0;
    for (const auto& [e, count] : directed) {
      repeated += count != 1;
      unpaired += !directed.contains({e.second, e.first});
    }
    EXPECT_EQ(repeated, 0u) << mesh.name;
    const MeshAdjacency adjacency(mesh.soup());
    if (mesh.name == "height field") {
      EXPECT_GT(unpaired, 0u) << mesh.name << " has a border";
      continue;
    }
    EXPECT_EQ(unpaired, 0u) << mesh.name;
    EXPECT_EQ(adjacency.edges.size() * 2, mesh.triangles.size() * 3) << mesh.name;
    EXPECT_EQ(adjacency.vertices.size(), mesh.positions.size()) << mesh.name;
    // Six times the signed volume, Σ v0 · (v1 × v2), in double: of order 1 against rounding
    // errors of order 10^-12.
    double volume = 0;
    for (const kdt::Triangle& t : mesh.soup()) {
      const double a[3] = {t.v0.x, t.v0.y, t.v0.z}, b[3] = {t.v1.x, t.v1.y, t.v1.z},
                   c[3] = {t.v2.x, t.v2.y, t.v2.z};
      volume += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
                a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    EXPECT_GT(volume, 0.1) << mesh.name << " is wound inward";
  }
}

void checkGenerated(std::size_t which, std::size_t random, std::size_t aimed) {
  const test::IndexedMesh mesh = test::standardMeshes().at(which);
  checkMesh(mesh.name, mesh.soup(), random, aimed);
}

TEST(Oracle, IcosphereHasNoLeaksAndHitsWithinTheErrorBound) {
  checkGenerated(0, 2000, 22000);
}
TEST(Oracle, TorusKnotHasNoLeaksAndHitsWithinTheErrorBound) {
  checkGenerated(1, 2000, 22000);
}
TEST(Oracle, DisplacedSphereHasNoLeaksAndHitsWithinTheErrorBound) {
  checkGenerated(2, 2000, 22000);
}
TEST(Oracle, SliverFanHasNoLeaksAndHitsWithinTheErrorBound) {
  checkGenerated(3, 2000, 12000);
}
TEST(Oracle, HeightFieldHasNoLeaksAndHitsWithinTheErrorBound) {
  checkGenerated(4, 2000, 22000);
}

}  // namespace
}  // namespace kdtrace::oracle
