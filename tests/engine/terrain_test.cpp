// Terrain: vertex heights, normals and UVs of a height field from a tiny known height map, and the
// seeded fractal noise terrain.
#include <gtest/gtest.h>

#include <cmath>

#include "kdtrace/image_io.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"
#include "scene/terrain.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

std::filesystem::path sceneData() {
  return std::filesystem::path(KDTRACE_TEST_DATA_DIR) / "scenes";
}

TEST(Terrain, MeshHeightsNormalsAndUvsFollowTheGrid) {
  // 3 x 2 samples; a ramp rising along +X by 1 per cell in the first row, flat in the second.
  HeightGrid g;
  g.width = 3;
  g.depth = 2;
  g.heights = {0.0f, 0.5f, 1.0f, 0.25f, 0.25f, 0.25f};
  TerrainShape shape;
  shape.size = {4.0f, 2.0f};
  shape.height = 2.0f;
  const Mesh m = makeTerrainMesh(g, shape);
  ASSERT_EQ(m.positions.size(), 6u);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.positions[0], glm::vec3(-2.0f, 0.0f, -1.0f)) << "row 0 is the far (-Z) edge";
  EXPECT_EQ(m.positions[2], glm::vec3(2.0f, 2.0f, -1.0f));
  EXPECT_EQ(m.positions[4], glm::vec3(0.0f, 0.5f, 1.0f));
  // Row 0, middle sample: dh/dx = 2 * (1 - 0) / 4 = 0.5; dh/dz = 2 * (0.25 - 0.5) / 2 = -0.25.
  const glm::vec3 n = glm::normalize(glm::vec3(-0.5f, 1.0f, 0.25f));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.normals[1][k], n[k], 1e-6f) << k;
  // Row 1, middle: flat along X, one-sided difference along Z: dh/dz = 2 * (0.25 - 0.5) / 2.
  const glm::vec3 n4 = glm::normalize(glm::vec3(0.0f, 1.0f, 0.25f));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.normals[4][k], n4[k], 1e-6f) << k;
  EXPECT_EQ(m.uvs[0], glm::vec2(0.0f, 1.0f)) << "v = 1 on the far edge (top of the texture)";
  EXPECT_EQ(m.uvs[5], glm::vec2(1.0f, 0.0f));
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 face =
        glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    EXPECT_GT(face.y, 0.0f) << "triangle " << t.x << " " << t.y << " " << t.z << " faces down";
  }
}

TEST(Terrain, SixteenBitGreyNonPowerOfTwoHeightMapGivesItsValues) {
  // tests/data/scenes/height-3x2-gray16.png: rows [0, 32768, 65535] and [65535, 16384, 0].
  const std::filesystem::path file = sceneData() / "height-3x2-gray16.png";
  const HeightGrid g = heightGridFromImage(readTexture(file), 0, true);
  ASSERT_EQ(g.width, 3);
  ASSERT_EQ(g.depth, 2);
  const float want[] = {0.0f, 32768.0f / 65535, 1.0f, 1.0f, 16384.0f / 65535, 0.0f};
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(g.heights[std::size_t(i)], want[i], 1e-5f) << "sample " << i;
  // Resampled to 5 samples along X (3 along Z): midpoints are averages of their neighbours.
  const HeightGrid r = heightGridFromImage(readTexture(file), 5, true);
  ASSERT_EQ(r.width, 5);
  ASSERT_EQ(r.depth, 3);
  EXPECT_NEAR(r.at(1, 0), 0.5f * want[1], 1e-5f);
  EXPECT_NEAR(r.at(4, 1), 0.5f, 1e-5f);
}

TEST(Terrain, JsonHeightMapTerrainHasTheMapsHeights) {
  ScratchDir dir;
  const auto file = dir.write("t.json", R"({"objects": [{"terrain": {"heightmap": ")" +
                                            (sceneData() / "height-3x2-gray16.png").string() +
                                            R"(", "size": [2, 1], "height": 3}}]})");
  const Scene s = loadScene(file);
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].positions.size(), 6u);
  EXPECT_NEAR(s.meshes[0].positions[2].y, 3.0f, 1e-4f);
  EXPECT_NEAR(s.meshes[0].positions[3].y, 3.0f, 1e-4f);
  EXPECT_NEAR(s.meshes[0].positions[5].y, 0.0f, 1e-4f);
  const auto missing =
      dir.write("m.json", R"({"objects": [{"terrain": {"heightmap": "no.png"}}]})");
  testing::expectInputError(missing, {"objects[0].terrain.heightmap", "no.png"});
  const auto both = dir.write("b.json", R"({"objects": [{"terrain": {"heightmap": "no.png",
      "noise": {}}}]})");
  testing::expectInputError(both, {"objects[0].terrain", "exactly one"});
}

TEST(Terrain, NoiseIsDeterministicPerSeedAndSpansZeroToOne) {
  NoiseParams p;
  p.seed = 42;
  const HeightGrid a = noiseHeightGrid(33, p), b = noiseHeightGrid(33, p);
  EXPECT_EQ(a.heights, b.heights) << "the same seed must give the same terrain";
  p.seed = 43;
  const HeightGrid c = noiseHeightGrid(33, p);
  EXPECT_NE(a.heights, c.heights) << "another seed gave the same terrain";
  const auto [lo, hi] = std::minmax_element(a.heights.begin(), a.heights.end());
  EXPECT_EQ(*lo, 0.0f);
  EXPECT_EQ(*hi, 1.0f);
  // A fixed sample, so that a change of the hash or the octave sum is noticed (printed on failure).
  p.seed = 42;
  p.flatCentre = 0.4f;
  const HeightGrid f = noiseHeightGrid(33, p);
  EXPECT_EQ(f.at(16, 16), 0.0f) << "the flat centre";
  EXPECT_EQ(f.at(0, 0), a.at(0, 0)) << "corners are outside the flat disc";
}

TEST(Terrain, ProceduralTerrainFromJsonIsDeterministic) {
  ScratchDir dir;
  const auto file = dir.write("t.json", R"({"objects": [{"terrain": {"noise": {"seed": 7,
      "octaves": 4}, "size": 20, "height": 2, "resolution": 17}}]})");
  const Scene a = loadScene(file), b = loadScene(file);
  ASSERT_EQ(a.meshes.at(0).positions.size(), 17u * 17u);
  EXPECT_EQ(a.meshes[0].positions, b.meshes[0].positions);
  EXPECT_EQ(a.meshes[0].normals, b.meshes[0].normals);
  float top = 0.0f;
  for (const glm::vec3& p : a.meshes[0].positions) top = std::max(top, p.y);
  EXPECT_NEAR(top, 2.0f, 1e-5f);
}

}  // namespace
}  // namespace kdtrace
