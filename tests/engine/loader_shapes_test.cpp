// Built-in shapes and the mesh clean-up every loader runs: outward unit normals, smooth normals
// where a mesh has none, and degenerate triangles dropped and counted.
#include <gtest/gtest.h>

#include <random>

#include "kdtrace/error.h"
#include "scene/mesh_utils.h"
#include "scene/shapes.h"

namespace kdtrace {
namespace {

void expectOutwardUnitNormals(const Mesh& m, glm::vec3 centre, const char* what) {
  ASSERT_EQ(m.normals.size(), m.positions.size()) << what;
  ASSERT_EQ(m.uvs.size(), m.positions.size()) << what;
  for (std::size_t i = 0; i < m.normals.size(); ++i) {
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f) << what << " normal " << i;
    EXPECT_GT(glm::dot(m.normals[i], m.positions[i] - centre), 0.0f) << what << " normal " << i;
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const glm::uvec3 t = m.triangles[i];
    const glm::vec3 g =
        glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    EXPECT_GT(glm::dot(g, m.normals[t.x]), 0.0f) << what << " triangle " << i << " winding";
  }
}

TEST(LoaderShapes, SphereBoxPlaneHaveOutwardUnitNormalsAndNoDegenerates) {
  const Mesh sphere = makeSphere(2.0f, 12);
  expectOutwardUnitNormals(sphere, glm::vec3(0.0f), "sphere");
  for (const glm::vec3& p : sphere.positions) EXPECT_NEAR(glm::length(p), 2.0f, 1e-5f);
  EXPECT_EQ(sphere.triangles.size(), 2u * 12u * (6u - 1u));
  expectOutwardUnitNormals(makeBox({1, 2, 3}), glm::vec3(0.0f), "box");
  expectOutwardUnitNormals(makePlane({2, 3}), glm::vec3(0, -1, 0), "plane");
  for (const Mesh& m : {sphere, makeBox({1, 2, 3}), makePlane({2, 3})})
    for (const glm::uvec3& t : m.triangles) EXPECT_FALSE(isDegenerate(m, t)) << m.name;
}

TEST(LoaderShapes, SmoothNormalsOfASphereWithoutNormalsPointOutwards) {
  Mesh sphere = makeSphere(1.5f, 24);
  const std::vector<glm::vec3> exact = sphere.normals;
  sphere.normals.clear();
  LoadStats stats;
  finishMesh(sphere, {}, stats, "sphere");
  EXPECT_EQ(stats.normalsComputed, 1u);
  ASSERT_EQ(sphere.normals.size(), exact.size());
  for (std::size_t i = 0; i < exact.size(); ++i) {
    EXPECT_NEAR(glm::length(sphere.normals[i]), 1.0f, 1e-5f) << "vertex " << i;
    // The area-weighted average of the faces round a vertex is within a few degrees of the
    // sphere's normal there (24 segments: faces 15° apart). The seam column is duplicated, so its
    // vertices see only one side of the fan: allow more there.
    EXPECT_GT(glm::dot(sphere.normals[i], exact[i]), 0.95f) << "vertex " << i;
  }
}

TEST(LoaderShapes, DegenerateTrianglesAreDroppedAndCountedInOrder) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {1e-30f, 0, 0}, {0, 1e-30f, 0}};
  m.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 1, 3}, {1, 2, 0}, {0, 4, 5}, {2, 1, 0}};
  LoadStats stats;
  finishMesh(m, {}, stats, "test");
  // Dropped: a repeated vertex, three collinear points, and one whose cross product underflows.
  EXPECT_EQ(stats.degenerateTrianglesDropped, 3u);
  const std::vector<glm::uvec3> want = {{0, 1, 2}, {1, 2, 0}, {2, 1, 0}};
  EXPECT_EQ(m.triangles, want);

  Mesh kept = m;
  kept.triangles = {{0, 0, 1}, {0, 1, 2}};
  kept.normals.clear();
  LoadStats keptStats;
  finishMesh(kept, LoadOptions{.keepDegenerate = true}, keptStats, "test");
  EXPECT_EQ(keptStats.degenerateTrianglesDropped, 0u);
  EXPECT_EQ(kept.triangles.size(), 2u);
}

TEST(LoaderShapes, TransformMovesPositionsAndTurnsNormalsByInverseTranspose) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.2f, 3.0f);
  for (int trial = 0; trial < 20; ++trial) {
    const glm::vec3 scale(u(rng), u(rng), u(rng));
    const glm::vec3 shift(u(rng), -u(rng), u(rng));
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(shift, 1.0f);
    m[0][0] = scale.x;
    m[1][1] = scale.y;
    m[2][2] = scale.z;
    Mesh sphere = makeSphere(1.0f, 8);
    transformMesh(sphere, m, "test");
    // An ellipsoid (x/a)²+... = 1: its normal is proportional to (x/a², y/b², z/c²).
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
      const glm::vec3 p = (sphere.positions[i] - shift) / scale;
      EXPECT_NEAR(glm::length(p), 1.0f, 1e-4f) << "trial " << trial << " vertex " << i;
      const glm::vec3 want = glm::normalize(p / scale);
      EXPECT_GT(glm::dot(sphere.normals[i], want), 1.0f - 1e-4f)
          << "trial " << trial << " scale " << scale.x << "," << scale.y << "," << scale.z;
    }
  }
}

TEST(LoaderShapes, MirrorTransformKeepsWindingConsistentWithNormals) {
  Mesh box = makeBox({1, 1, 1});
  glm::mat4 mirror(1.0f);
  mirror[0][0] = -1.0f;
  transformMesh(box, mirror, "test");
  expectOutwardUnitNormals(box, glm::vec3(0.0f), "mirrored box");
}

TEST(LoaderShapes, ValidationRejectsNonFiniteAndOutOfRange) {
  Mesh m = makePlane({1, 1});
  m.positions[2].y = NAN;
  EXPECT_THROW(validateMesh(m, "x"), InputError);
  m = makePlane({1, 1});
  m.triangles[1].z = 4;
  try {
    validateMesh(m, "file.obj");
    ADD_FAILURE() << "index 4 of 4 vertices accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangle 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kdtrace
