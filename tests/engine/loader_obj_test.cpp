// OBJ/MTL loading: face order, fan triangulation, MTL -> Phong, and bad files rejected.
#include <gtest/gtest.h>

#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::assetsDir;
using testing::dataDir;
using testing::expectInputError;
using testing::ScratchDir;

/// The world-space corners of every triangle, in global id order (meshes concatenated).
std::vector<std::array<glm::vec3, 3>> corners(const Scene& s) {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const Mesh& m : s.meshes)
    for (const glm::uvec3& t : m.triangles)
      out.push_back({m.positions[t.x], m.positions[t.y], m.positions[t.z]});
  return out;
}

TEST(LoaderObj, KeepDegenerateKeepsEveryTriangleInFileOrder) {
  // Triangle i has its first corner at x = i, so the order can be read back. Faces 2 and 4 are
  // degenerate (a repeated vertex, and three collinear points); materials switch mid-file.
  ScratchDir dir;
  dir.write("two.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
  std::string obj = "mtllib two.mtl\n";
  for (int i = 0; i < 6; ++i)
    obj += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\nv " +
           std::to_string(i) + " 0 1\nv " + std::to_string(i) + " 2 0\n";
  const char* faces[6] = {"1 2 3", "5 6 7", "9 9 10", "13 14 15", "17 18 20", "21 22 23"};
  for (int i = 0; i < 6; ++i)
    obj += std::string(i % 3 == 0   ? "usemtl a\n"
                       : i % 3 == 1 ? "usemtl b\n"
                                    : "") +
           "f " + faces[i] + "\n";
  const auto file = dir.write("order.obj", obj);

  const Scene kept = loadScene(file, LoadOptions{.keepDegenerate = true});
  const auto tris = corners(kept);
  ASSERT_EQ(tris.size(), 6u) << obj;
  for (int i = 0; i < 6; ++i) EXPECT_EQ(tris[i][0].x, float(i)) << "triangle " << i << "\n" << obj;
  EXPECT_EQ(kept.loadStats.degenerateTrianglesDropped, 0u);

  const Scene dropped = loadScene(file);
  const auto rest = corners(dropped);
  ASSERT_EQ(rest.size(), 4u) << obj;
  EXPECT_EQ(dropped.loadStats.degenerateTrianglesDropped, 2u);
  const float order[4] = {0, 1, 3, 5};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rest[i][0].x, order[i]) << "triangle " << i;
}

TEST(LoaderObj, PolygonsAreFanTriangulated) {
  ScratchDir dir;
  const auto file =
      dir.write("pent.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
  const Scene s = loadScene(file, LoadOptions{.keepDegenerate = true});
  const auto tris = corners(s);
  ASSERT_EQ(tris.size(), 3u);
  const glm::vec3 first(0, 0, 0);
  for (const auto& t : tris) EXPECT_EQ(t[0], first) << "fan must start at the first corner";
  EXPECT_EQ(tris[1][1], glm::vec3(3, 1, 0));
  EXPECT_EQ(tris[2][2], glm::vec3(-1, 1, 0));
}

TEST(LoaderObj, MtlTermsMapToPhong) {
  const Scene s = loadScene(dataDir() / "quad.obj");
  ASSERT_EQ(s.materials.size(), 3u);  // default + glassy + matte
  const Material& g = s.materials[1];
  EXPECT_EQ(g.name, "glassy");
  EXPECT_EQ(g.ka, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(g.kd, glm::vec3(0.4f, 0.5f, 0.6f));
  EXPECT_EQ(g.ks, glm::vec3(0.7f, 0.8f, 0.9f));
  EXPECT_FLOAT_EQ(g.shininess, 50.0f);
  EXPECT_FLOAT_EQ(g.ior, 1.33f);
  EXPECT_EQ(g.kt, glm::vec3(0.75f)) << "d 0.25 -> kt = 1 - d";
  EXPECT_EQ(g.kr, g.ks) << "illum 7 -> kr = Ks";
  ASSERT_GE(g.diffuseTexture, 0);
  EXPECT_EQ(s.textures.at(g.diffuseTexture).width, 2);
  const Material& m = s.materials[2];
  EXPECT_EQ(m.kr, glm::vec3(0.0f)) << "illum 2 has no mirror term";
  EXPECT_EQ(m.kt, glm::vec3(0.0f));
  EXPECT_EQ(m.diffuseTexture, -1);

  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].material, 1);
  EXPECT_EQ(s.meshes[0].triangles.size(), 2u);
  EXPECT_EQ(s.meshes[0].uvs.size(), s.meshes[0].positions.size());
  EXPECT_EQ(s.meshes[0].normals[0], glm::vec3(0, 0, 1)) << "file normals are kept";
  EXPECT_EQ(s.meshes[1].material, 2);
  EXPECT_TRUE(s.meshes[1].uvs.empty());
  EXPECT_EQ(s.loadStats.normalsComputed, 1u) << "only the triangle without vn";
  // A whole-file scene gets a camera that sees the meshes and a light.
  EXPECT_EQ(s.lights.size(), 1u);
  EXPECT_GT(glm::length(s.camera.position - s.camera.lookAt), 0.0f);
}

TEST(LoaderObj, NonFiniteVertexIsAnInputErrorNamingTheLine) {
  ScratchDir dir;
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "abc", "1.0.0"}) {
    const auto file =
        dir.write("bad.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 ") + bad + " 0\nf 1 2 3\n");
    SCOPED_TRACE(bad);
    expectInputError(file, {"line 3", bad});
  }
}

TEST(LoaderObj, IndexOutOfRangeIsAnInputError) {
  ScratchDir dir;
  expectInputError(dir.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"),
                   {"face 2", "vertex index 4 out of range", "3 defined"});
  expectInputError(dir.write("b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"),
                   {"face 1", "out of range"});
  expectInputError(dir.write("c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n"),
                   {"face 1", "normal index 2 out of range"});
  expectInputError(dir.write("d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), {"cannot parse"});
}

TEST(LoaderObj, MissingTextureIsAnInputErrorNamingTheObjAndMaterial) {
  ScratchDir dir;
  dir.write("t.mtl", "newmtl skin\nKd 1 1 1\nmap_Kd nowhere.png\n");
  expectInputError(
      dir.write("t.obj", "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl skin\nf 1 2 3\n"),
      {"material \"skin\" map_Kd", "nowhere.png"});
}

TEST(LoaderObj, MtlAndTextureReferencesMustStayInTheObjFolder) {
  ScratchDir dir;
  dir.write("up.mtl", "newmtl a\nKd 1 0 0\n");
  dir.write("in/t.ppm", "P3\n1 1\n255\n1 2 3\n");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
  expectInputError(dir.write("in/a.obj", "mtllib ../up.mtl\n" + tri),
                   {"line 1", "mtllib \"../up.mtl\"", "escapes"});
  dir.write("in/b.mtl", "newmtl a\nmap_Kd ../in/../../x.ppm\n");
  expectInputError(dir.write("in/b.obj", "mtllib b.mtl\n" + tri), {"map_Kd", "escapes"});
  dir.write("in/c.mtl", "newmtl a\nmap_Kd ./t.ppm\n");
  EXPECT_EQ(loadScene(dir.write("in/c.obj", "mtllib c.mtl\n" + tri)).textures.size(), 1u);
}

TEST(LoaderObj, MissingFileIsAnInputError) {
  ScratchDir dir;
  expectInputError(dir.path() / "nothing.obj", {"not found"});
}

// On the team's assets; compiled only where they were found (tests/CMakeLists.txt).
#if KDTRACE_HAVE_ASSETS
TEST(LoaderObj, StanfordBunnyHasAllItsTriangles) {
  const auto file = assetsDir() / "meshes" / "stanford-bunny.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "asset missing: " << file;
  const Scene kept = loadScene(file, LoadOptions{.keepDegenerate = true});
  EXPECT_EQ(kept.triangleCount(), 69451u);
  const Scene s = loadScene(file);
  EXPECT_EQ(s.triangleCount() + s.loadStats.degenerateTrianglesDropped, 69451u);
  EXPECT_EQ(s.loadStats.normalsComputed, s.meshes.size()) << "the bunny has no vn";
}
#endif

// On the team's assets; compiled only where they were found (tests/CMakeLists.txt).
#if KDTRACE_HAVE_ASSETS
TEST(LoaderObj, CornellBoxQuadsAndMaterialsLoad) {
  const auto file = assetsDir() / "meshes" / "cornell-box" / "CornellBox-Original.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "asset missing: " << file;
  const Scene s = loadScene(file, LoadOptions{.keepDegenerate = true});
  EXPECT_EQ(s.triangleCount(), 36u);
  EXPECT_GT(s.materials.size(), 3u);
}
#endif

}  // namespace
}  // namespace kdtrace
