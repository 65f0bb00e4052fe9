// glTF meshes that several nodes use: stored once in object space with one Instance per node (its
// world matrix); a mesh that one node uses stays flattened. A JSON scene that places such a file
// more than once multiplies its placements by the file's own.
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::base64;
using testing::ScratchDir;

/// The triangle (0,0,0) (1,0,0) (0,1,0), uint16-indexed, as a data URI.
std::string triangleUri() {
  std::vector<unsigned char> b(44, 0);
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(b.data(), p, sizeof p);
  const std::uint16_t idx[3] = {0, 1, 2};
  std::memcpy(b.data() + 36, idx, sizeof idx);
  return "data:application/octet-stream;base64," + base64(b);
}

/// Meshes "shared" and "single" (the same triangle); `nodes` and the scene's root nodes as given.
std::string twoMeshGltf(const std::string& nodes, const std::string& roots) {
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": )" + roots + R"(}], "nodes": )" +
         nodes + R"(,
    "meshes": [{"name": "shared", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]},
               {"name": "single", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "buffers": [{"byteLength": 44, "uri": ")" +
         triangleUri() + R"("}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

/// "shared" at node 0 (translated) and under a translated parent (scaled, mirrored in x);
/// "single" at node 1, translated.
const std::string kNodes = R"([{"mesh": 0, "translation": [1, 0, 0]},
  {"mesh": 1, "translation": [0, 3, 0]},
  {"translation": [0, 0, -5], "children": [3]},
  {"mesh": 0, "scale": [-2, 2, 0.5]}])";
const std::string kRoots = "[0, 1, 2]";

glm::mat4 translate(float x, float y, float z) {
  return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z));
}
const glm::mat4 kFirst = translate(1, 0, 0);
const glm::mat4 kSecond = translate(0, 0, -5) * glm::scale(glm::mat4(1.0f), glm::vec3(-2, 2, 0.5f));

TEST(LoaderGltfInstances, AMeshOfSeveralNodesIsStoredOnceWithOneInstancePerNode) {
  ScratchDir dir;
  const Scene s = loadScene(dir.write("m.gltf", twoMeshGltf(kNodes, kRoots)));
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].name, "shared/0");
  EXPECT_TRUE(s.meshes[0].instanced);
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0)) << "object space";
  EXPECT_EQ(s.meshes[1].name, "single/0");
  EXPECT_FALSE(s.meshes[1].instanced);
  EXPECT_EQ(s.meshes[1].positions[1], glm::vec3(1, 3, 0)) << "flattened, as before";
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[0].firstMesh, 0u);
  EXPECT_EQ(s.instances[0].meshCount, 1u);
  EXPECT_EQ(s.instances[0].objectToWorld, kFirst);
  EXPECT_EQ(s.instances[1].objectToWorld, kSecond) << "the node's world matrix, mirror included";
  EXPECT_EQ(s.drawnTriangleCount(), 3u);
}

TEST(LoaderGltfInstances, MeshesOfOneNodeEachLoadAsBefore) {
  ScratchDir dir;
  const Scene s =
      loadScene(dir.write("m.gltf", twoMeshGltf(R"([{"mesh": 0}, {"mesh": 1}])", "[0, 1]")));
  EXPECT_TRUE(s.instances.empty());
  for (const Mesh& m : s.meshes) EXPECT_FALSE(m.instanced);
}

TEST(LoaderGltfInstances, AJsonPlacementOfTheFileComposesWithItsNodes) {
  ScratchDir dir;
  dir.write("m.gltf", twoMeshGltf(kNodes, kRoots));
  const Scene s = loadScene(dir.write("scene.json", R"({"objects": [
    {"mesh": "m.gltf", "transform": {"translate": [0, 0, 10]}}]})"));
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[1].positions[1], glm::vec3(1, 3, 10));
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[0].objectToWorld, translate(0, 0, 10) * kFirst);
  EXPECT_EQ(s.instances[1].objectToWorld, translate(0, 0, 10) * kSecond);
}

TEST(LoaderGltfInstances, AFilePlacedTwiceIsStoredOnceAndPlacesAllItsParts) {
  ScratchDir dir;
  dir.write("m.gltf", twoMeshGltf(kNodes, kRoots));
  const Scene s = loadScene(dir.write("scene.json", R"({"objects": [
    {"mesh": "m.gltf", "transform": {"translate": [0, 0, 10]}},
    {"mesh": "m.gltf", "transform": {"translate": [0, 0, 20]}}]})"));
  ASSERT_EQ(s.meshes.size(), 2u) << "the file's two meshes once";
  EXPECT_EQ(s.meshes[0].name, "single/0") << "the file's flattened meshes come first";
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 3, 0)) << "in the file's space";
  EXPECT_EQ(s.meshes[1].name, "shared/0");
  for (const Mesh& m : s.meshes) EXPECT_TRUE(m.instanced) << m.name;
  ASSERT_EQ(s.instances.size(), 6u) << "two placements of three parts";
  for (int k = 0; k < 2; ++k) {
    const glm::mat4 at = translate(0, 0, 10.0f * float(k + 1));
    const Instance* i = &s.instances[std::size_t(3 * k)];
    EXPECT_EQ(i[0].firstMesh, 0u);
    EXPECT_EQ(i[0].objectToWorld, at);
    EXPECT_EQ(i[1].firstMesh, 1u);
    EXPECT_EQ(i[1].objectToWorld, at * kFirst);
    EXPECT_EQ(i[2].firstMesh, 1u);
    EXPECT_EQ(i[2].objectToWorld, at * kSecond);
  }
  EXPECT_EQ(s.drawnTriangleCount(), 6u);
}

TEST(LoaderGltfInstances, ASingularNodeMatrixOnASharedMeshIsAnError) {
  ScratchDir dir;
  const auto file = dir.write(
      "m.gltf", twoMeshGltf(R"([{"mesh": 0}, {"mesh": 0, "scale": [1, 0, 1]}])", "[0, 1]"));
  testing::expectInputError(file, {"singular"});
}

}  // namespace
}  // namespace kdtrace
