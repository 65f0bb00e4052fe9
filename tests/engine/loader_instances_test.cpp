// JSON scenes' instances: a geometry (mesh file, shape, terrain) placed more than once is stored
// once in object space with one Instance per placement; placed once, it is flattened as before.
// instance_of resolves names (forward, through chains) and mesh paths; bad references are errors
// naming the file and the JSON path.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::expectInputError;
using testing::ScratchDir;

/// Two groups with two materials: two meshes per reference.
const std::string kTwoPartObj =
    "mtllib parts.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "g trunk\nusemtl bark\nf 1 2 3\ng crown\nusemtl leaves\nf 1 3 4\n";
const std::string kTwoPartMtl = "newmtl bark\nKd 0.4 0.3 0.2\nnewmtl leaves\nKd 0.1 0.6 0.1\n";

std::string scene(const std::string& objects) {
  return R"({"materials": {"red": {"kd": [1, 0, 0]}}, "objects": [)" + objects + "]}";
}

Scene loadIn(const ScratchDir& dir, const std::string& objects) {
  dir.write("parts.obj", kTwoPartObj);
  dir.write("parts.mtl", kTwoPartMtl);
  return loadScene(dir.write("scene.json", scene(objects)));
}

std::string text(const glm::mat4& m) {
  std::string s;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) s += std::to_string(m[c][r]) + " ";
    s += "\n";
  }
  return s;
}

TEST(LoaderInstances, MeshFileReferencedTwiceIsStoredOnceWithOneInstancePerReference) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"({"mesh": "parts.obj", "transform": {"translate": [1, 2, 3]}},
                                 {"mesh": "parts.obj", "transform": {"scale": 2}})");
  ASSERT_EQ(s.meshes.size(), 2u) << "each of the file's two meshes once";
  for (const Mesh& m : s.meshes) EXPECT_TRUE(m.instanced) << m.name;
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0)) << "object space: no transform applied";
  EXPECT_EQ(s.materials.size(), 4u) << "default, red and the MTL's two, read once";
  ASSERT_EQ(s.instances.size(), 2u);
  for (const Instance& i : s.instances) {
    EXPECT_EQ(i.firstMesh, 0u);
    EXPECT_EQ(i.meshCount, 2u);
  }
  EXPECT_EQ(s.instances[0].objectToWorld, glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)));
  EXPECT_EQ(s.instances[1].objectToWorld, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
  EXPECT_EQ(s.triangleCount(), 2u);
  EXPECT_EQ(s.drawnTriangleCount(), 4u);
}

TEST(LoaderInstances, MeshFileReferencedOnceIsFlattenedIntoWorldSpace) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"({"mesh": "parts.obj", "transform": {"translate": [1, 2, 3]}})");
  EXPECT_TRUE(s.instances.empty());
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_FALSE(s.meshes[0].instanced);
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(2, 2, 3));
}

TEST(LoaderInstances, TheSameFileWithAnotherMaterialIsAnotherGeometry) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"({"mesh": "parts.obj"}, {"mesh": "parts.obj", "material": "red"})");
  EXPECT_TRUE(s.instances.empty()) << "each (file, material) is placed once: both flattened";
  ASSERT_EQ(s.meshes.size(), 4u);
  EXPECT_EQ(s.materials[s.meshes[2].material].name, "red");
  EXPECT_NE(s.materials[s.meshes[0].material].name, "red");
}

TEST(LoaderInstances, SpellingsOfOnePathAreOneFile) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"({"mesh": "parts.obj"}, {"mesh": "./sub/../parts.obj"})");
  EXPECT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.instances.size(), 2u);
}

TEST(LoaderInstances, MirroringAndNonUniformScaleReachObjectToWorldUnchanged) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"(
    {"mesh": "parts.obj", "transform": {"matrix": [[-1, 0, 0, 5], [0, 2, 0, 0], [0, 0, 0.5, -1],
                                                   [0, 0, 0, 1]]}},
    {"mesh": "parts.obj", "transform": {"scale": [3, -0.25, 7], "translate": [0, 1, 0]}})");
  ASSERT_EQ(s.instances.size(), 2u);
  glm::mat4 written(1.0f);
  written[0][0] = -1.0f;
  written[1][1] = 2.0f;
  written[2][2] = 0.5f;
  written[3] = glm::vec4(5, 0, -1, 1);
  EXPECT_EQ(s.instances[0].objectToWorld, written) << text(s.instances[0].objectToWorld);
  const glm::mat4 trs =
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)), glm::vec3(3, -0.25f, 7));
  EXPECT_EQ(s.instances[1].objectToWorld, trs) << text(s.instances[1].objectToWorld);
  // Mirroring is left to the instance: the stored winding is the file's.
  EXPECT_EQ(s.meshes[0].triangles[0], glm::uvec3(0, 1, 2));
}

TEST(LoaderInstances, InstanceOfANamedShapeInstancesItWithEachPlacementsOwnTransform) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"(
    {"name": "ball", "shape": "sphere", "segments": 8, "material": "red",
     "transform": {"translate": [0, 1, 0]}},
    {"instance_of": "ball", "transform": {"translate": [4, 0, 0]}})");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_TRUE(s.meshes[0].instanced);
  EXPECT_EQ(s.meshes[0].name, "ball");
  EXPECT_EQ(s.materials[s.meshes[0].material].name, "red");
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[0].objectToWorld[3], glm::vec4(0, 1, 0, 1)) << "the shape's own placement";
  EXPECT_EQ(s.instances[1].objectToWorld[3], glm::vec4(4, 0, 0, 1))
      << "the shape's geometry before its own transform, then the instance's";
}

TEST(LoaderInstances, ChainsResolveToTheRootAndMayPointForward) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"(
    {"instance_of": "middle", "transform": {"translate": [0, 0, 9]}},
    {"name": "middle", "instance_of": "box", "transform": {"translate": [0, 0, 5]}},
    {"name": "box", "shape": "box"},
    {"name": "unused twice", "shape": "plane"}, {"name": "unused twice", "shape": "plane"})");
  ASSERT_EQ(s.meshes.size(), 3u) << "the box once, and the two planes flattened";
  EXPECT_TRUE(s.meshes[0].instanced);
  ASSERT_EQ(s.instances.size(), 3u);
  EXPECT_EQ(s.instances[0].objectToWorld[3], glm::vec4(0, 0, 9, 1));
  EXPECT_EQ(s.instances[1].objectToWorld[3], glm::vec4(0, 0, 5, 1));
  for (const Instance& i : s.instances) EXPECT_EQ(i.firstMesh, 0u);
}

TEST(LoaderInstances, InstanceOfAPathSharesTheFileWithItsMeshObjects) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"({"mesh": "parts.obj"},
                                 {"instance_of": "parts.obj", "transform": {"translate": [2, 0, 0]}})");
  EXPECT_EQ(s.meshes.size(), 2u);
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[1].objectToWorld[3], glm::vec4(2, 0, 0, 1));
}

TEST(LoaderInstances, AnInstanceOfAFileNothingElsePlacesIsFlattened) {
  ScratchDir dir;
  const Scene s =
      loadIn(dir, R"({"instance_of": "parts.obj", "transform": {"translate": [2, 0, 0]}})");
  EXPECT_TRUE(s.instances.empty());
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].positions[0], glm::vec3(2, 0, 0));
}

TEST(LoaderInstances, ANamedTerrainCanBeInstanced) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"(
    {"name": "hills", "terrain": {"noise": {"seed": 3}, "resolution": 8}},
    {"instance_of": "hills", "transform": {"translate": [10, 0, 0]}})");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].triangles.size(), 2u * 7 * 7);
  EXPECT_EQ(s.instances.size(), 2u);
}

TEST(LoaderInstances, FramingCameraSeesTheInstances) {
  ScratchDir dir;
  const Scene s = loadIn(dir, R"({"name": "b", "shape": "box"},
                                 {"instance_of": "b", "transform": {"translate": [100, 0, 0]}})");
  EXPECT_NEAR(s.camera.lookAt.x, 50.0f, 1e-3f) << "centre of both boxes";
}

struct BadReference {
  const char* what;
  std::string objects;
  std::vector<std::string> fragments;
};

TEST(LoaderInstances, BadReferencesNameTheFileAndTheJsonPath) {
  const std::vector<BadReference> cases = {
      {"unknown name",
       R"({"shape": "box"}, {"instance_of": "nothing"})",
       {"objects[1].instance_of", "no object is named \"nothing\""}},
      {"missing file", R"({"instance_of": "absent.obj"})", {"objects[0].instance_of", "not found"}},
      {"cycle",
       R"({"shape": "box"}, {"shape": "box"}, {"name": "a", "instance_of": "b"},
          {"name": "b", "instance_of": "a"})",
       {"objects[2].instance_of", "cycle", "\"a\" -> \"b\" -> \"a\""}},
      {"itself", R"({"name": "a", "instance_of": "a"})", {"objects[0].instance_of", "cycle"}},
      {"duplicate name",
       R"({"name": "a", "shape": "box"}, {"name": "a", "shape": "plane"}, {"instance_of": "a"})",
       {"objects[2].instance_of", "\"a\" names 2 objects (objects[0] and objects[1])"}},
      {"material key",
       R"({"name": "a", "shape": "box"}, {"instance_of": "a", "material": "gold"})",
       {"objects[1]", "unknown key \"material\""}},
      {"two kinds", R"({"instance_of": "a", "shape": "box"})", {"objects[0]", "exactly one of"}},
      {"not a string", R"({"instance_of": 3})", {"objects[0].instance_of", "expected a string"}},
  };
  for (const BadReference& c : cases) {
    SCOPED_TRACE(std::string(c.what) + ": " + c.objects);
    ScratchDir dir;
    expectInputError(dir.write("scene.json", scene(c.objects)), c.fragments);
  }
}

/// 10,000 instance_of objects of one box: the figure is printed; a release build must stay well
/// under a second (a debug or sanitizer build only reports it).
TEST(LoaderInstances, TenThousandInstanceOfObjectsLoadInWellUnderASecond) {
  ScratchDir dir;
  std::string objects = R"({"name": "box", "shape": "box"})";
  for (int i = 0; i < 10000; ++i)
    objects += R"(, {"instance_of": "box", "transform": {"translate": [)" +
               std::to_string(i % 100) + ", 0, " + std::to_string(i / 100) +
               R"(], "rotate": {"axis": [0, 1, 0], "angle": )" + std::to_string(i % 360) + "}}}";
  const auto file = dir.write("many.json", scene(objects));
  const auto start = std::chrono::steady_clock::now();
  const Scene s = loadScene(file);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("10,000 instance_of objects: loaded in %.3f s\n", seconds);
  EXPECT_EQ(s.instances.size(), 10001u);
  EXPECT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.drawnTriangleCount(), 12u * 10001);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LT(seconds, 0.5);
#endif
}

}  // namespace
}  // namespace kdtrace
