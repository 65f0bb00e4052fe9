#include "mesh_placements.h"

#include <random>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

namespace kdtrace::ui {
namespace {

glm::mat4 randomAffine(std::mt19937& rng) {
  std::uniform_real_distribution<float> entry(-2.0f, 2.0f);
  glm::mat4 m(1.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = entry(rng);
  return m;
}

// The normal matrix keeps normals perpendicular to the moved surface: for any two directions in
// the surface, the moved normal is perpendicular to both moved directions.
TEST(MeshPlacements, NormalMatrixKeepsNormalsPerpendicularToTheMovedSurface) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
  for (int trial = 0; trial < 500; ++trial) {
    const glm::mat4 m = randomAffine(rng);
    const float det = glm::determinant(glm::mat3(m));
    if (std::abs(det) < 0.05f) continue;  // nearly singular: the test's own rounding dominates
    const Placement p = placementOf(m);
    const glm::vec3 u(coord(rng), coord(rng), coord(rng)), v(coord(rng), coord(rng), coord(rng));
    const glm::vec3 n = glm::cross(u, v);
    const glm::vec3 movedN = glm::normalize(p.normalMatrix * n);
    const glm::vec3 movedU = glm::normalize(glm::mat3(m) * u);
    const glm::vec3 movedV = glm::normalize(glm::mat3(m) * v);
    ASSERT_NEAR(glm::dot(movedN, movedU), 0.0f, 1e-3f) << "trial " << trial << " det " << det;
    ASSERT_NEAR(glm::dot(movedN, movedV), 0.0f, 1e-3f) << "trial " << trial << " det " << det;
    // The moved normal stays on its side of the object's winding: towards cross(Au, Av) exactly
    // when the map keeps orientation, away from it when the map mirrors.
    const float side = glm::dot(movedN, glm::cross(movedU, movedV));
    ASSERT_EQ(side > 0.0f, det > 0.0f) << "trial " << trial << " det " << det;
    ASSERT_EQ(p.winding, det < 0.0f ? -1.0f : 1.0f) << "trial " << trial << " det " << det;
  }
}

TEST(MeshPlacements, EachMeshIsPlacedByTheInstancesWhoseRangeHoldsIt) {
  Scene s;
  s.meshes.resize(4);
  s.meshes[1].instanced = s.meshes[2].instanced = s.meshes[3].instanced = true;
  const glm::mat4 a = glm::mat4(2.0f), b = glm::mat4(-1.0f);
  s.instances = {{1, 2, a}, {2, 1, b}, {2, 5, a}};  // the last runs past the end: cut there
  const auto p = meshPlacements(s);
  ASSERT_EQ(p.size(), 4u);
  ASSERT_EQ(p[0].size(), 1u);  // not instanced: once, as stored
  EXPECT_EQ(p[0][0].objectToWorld, glm::mat4(1.0f));
  ASSERT_EQ(p[1].size(), 1u);
  EXPECT_EQ(p[1][0].objectToWorld, a);
  ASSERT_EQ(p[2].size(), 3u);
  EXPECT_EQ(p[2][0].objectToWorld, a);
  EXPECT_EQ(p[2][1].objectToWorld, b);
  EXPECT_EQ(p[2][1].winding, -1.0f);
  EXPECT_EQ(p[2][2].objectToWorld, a);
  ASSERT_EQ(p[3].size(), 1u);
}

TEST(MeshPlacements, AnInstancedMeshNoInstancePlacesHasNoPlacement) {
  Scene s;
  s.meshes.resize(2);
  s.meshes[1].instanced = true;
  const auto p = meshPlacements(s);
  EXPECT_EQ(p[0].size(), 1u);
  EXPECT_TRUE(p[1].empty());
}

}  // namespace
}  // namespace kdtrace::ui
