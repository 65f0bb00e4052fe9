// glTF structure checked before conversion: JSON types and index ranges with the JSON path of the
// first problem, asset.version, extensionsRequired/extensionsUsed, GLB headers; what is accepted
// but not rendered as written is a warning; sparse accessors are applied.
#include <gtest/gtest.h>

#include <cstring>

#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::base64;
using testing::loadErrorMessage;
using testing::ScratchDir;

template <typename T>
void append(std::vector<unsigned char>& out, std::initializer_list<T> values) {
  const std::size_t at = out.size();
  out.resize(at + values.size() * sizeof(T));
  std::memcpy(out.data() + at, values.begin(), values.size() * sizeof(T));
}

/// Bytes 0-35: three float positions; 36-41: uint16 indices 0 1 2 (+2 padding); 44-47: uint32
/// sparse index 2; 48-59: the float position (0, 2, 0) that replaces it.
std::string bufferUri() {
  std::vector<unsigned char> b;
  append<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  append<std::uint16_t>(b, {0, 1, 2, 0});
  append<std::uint32_t>(b, {2});
  append<float>(b, {0, 2, 0});
  return "data:application/octet-stream;base64," + base64(b);
}

struct Parts {
  std::string asset = R"({"version": "2.0"})";
  std::string nodes = R"([{"mesh": 0}])";
  std::string primitives = R"([{"attributes": {"POSITION": 0}, "indices": 1}])";
  std::string position = R"("bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3")";
  std::string extra;  ///< more top-level members, each with a leading comma
};

std::string gltf(const Parts& p) {
  return R"({"asset": )" + p.asset + R"(, "scenes": [{"nodes": [0]}], "nodes": )" + p.nodes +
         R"(, "meshes": [{"primitives": )" + p.primitives + R"(}],
    "buffers": [{"byteLength": 60, "uri": ")" +
         bufferUri() + R"("}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6},
                    {"buffer": 0, "byteOffset": 44, "byteLength": 4},
                    {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "accessors": [{)" +
         p.position +
         R"(}, {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}])" + p.extra +
         "}";
}

std::string errorOf(const ScratchDir& dir, const Parts& p) {
  return loadErrorMessage(dir.write("t.gltf", gltf(p)));
}

std::string prefix(const ScratchDir& dir) {
  return (dir.path() / "t.gltf").string() + ": ";
}

TEST(LoaderGltfStructure, PrimitivesWrittenAsAnObjectNameTheirJsonPath) {
  ScratchDir dir;
  Parts p;
  p.primitives = R"({"attributes": {"POSITION": 0}})";
  EXPECT_EQ(errorOf(dir, p),
            prefix(dir) + "meshes[0].primitives: expected an array, got an object");
}

TEST(LoaderGltfStructure, IndexOutOfRangeNamesItsPathAndTheCount) {
  ScratchDir dir;
  Parts p;
  p.nodes = R"([{"mesh": 5}])";
  EXPECT_EQ(errorOf(dir, p), prefix(dir) + "nodes[0].mesh: index 5 out of range (1 meshes)");
  p = Parts{};
  p.primitives = R"([{"attributes": {"POSITION": 0, "NORMAL": 7}}])";
  EXPECT_EQ(errorOf(dir, p),
            prefix(dir) +
                "meshes[0].primitives[0].attributes.NORMAL: index 7 out of range (2 "
                "accessors)");
}

TEST(LoaderGltfStructure, WrongTypesNameTheirJsonPath) {
  ScratchDir dir;
  Parts p;
  p.position = R"("bufferView": 0, "componentType": 5126, "count": "3", "type": "VEC3")";
  EXPECT_EQ(errorOf(dir, p), prefix(dir) + "accessors[0].count: expected an integer, got a string");
  p = Parts{};
  p.nodes = R"([{"mesh": 0, "translation": [1, 2]}])";
  EXPECT_EQ(errorOf(dir, p),
            prefix(dir) + "nodes[0].translation: expected an array of 3 numbers, got 2 elements");
}

TEST(LoaderGltfStructure, AssetVersionOtherThanTwoIsRefused) {
  ScratchDir dir;
  Parts p;
  p.asset = R"({"version": "1.0"})";
  EXPECT_EQ(errorOf(dir, p), prefix(dir) + R"(asset.version: "1.0": only glTF 2.x is read)");
  p.asset = R"({"generator": "x"})";
  EXPECT_EQ(errorOf(dir, p), prefix(dir) + R"(asset: missing required key "version")");
}

TEST(LoaderGltfStructure, RequiredExtensionNotImplementedIsAnErrorNamingIt) {
  ScratchDir dir;
  Parts p;
  p.extra = R"(, "extensionsUsed": ["KHR_draco_mesh_compression"],
               "extensionsRequired": ["KHR_draco_mesh_compression"])";
  EXPECT_EQ(errorOf(dir, p), prefix(dir) +
                                 R"(extensionsRequired[0]: "KHR_draco_mesh_compression" is )"
                                 "required by the file and not implemented (kdtrace reads "
                                 "KHR_lights_punctual, KHR_materials_emissive_strength, "
                                 "KHR_materials_ior, KHR_materials_transmission, "
                                 "KHR_texture_transform)");
}

TEST(LoaderGltfStructure, OptionalExtensionNotImplementedGivesOneWarning) {
  ScratchDir dir;
  Parts p;
  p.extra = R"(, "extensionsUsed": ["KHR_materials_clearcoat", "KHR_lights_punctual"])";
  const Scene s = loadScene(dir.write("t.gltf", gltf(p)));
  ASSERT_EQ(s.loadStats.warnings.size(), 1u);
  EXPECT_EQ(s.loadStats.warnings[0],
            prefix(dir) + R"(extensionsUsed[0]: "KHR_materials_clearcoat" is not implemented: )"
                          "ignored");
}

TEST(LoaderGltfStructure, TextureIndexMinusOneIsIgnoredWithAWarning) {
  ScratchDir dir;
  Parts p;
  p.primitives = R"([{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}])";
  p.extra = R"(, "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": -1}}}])";
  const Scene s = loadScene(dir.write("t.gltf", gltf(p)));
  ASSERT_EQ(s.loadStats.warnings.size(), 1u);
  EXPECT_EQ(s.loadStats.warnings[0],
            prefix(dir) +
                "materials[0].pbrMetallicRoughness.baseColorTexture.index: -1 names no "
                "texture: the reference is ignored");
  EXPECT_EQ(s.materials.back().diffuseTexture, -1);
}

TEST(LoaderGltfStructure, PointsAndLinesAreSkippedWithOneWarning) {
  ScratchDir dir;
  Parts p;
  p.primitives = R"([{"attributes": {"POSITION": 0}, "indices": 1},
                     {"attributes": {"POSITION": 0}, "mode": 0},
                     {"attributes": {"POSITION": 0}, "mode": 1}])";
  const Scene s = loadScene(dir.write("t.gltf", gltf(p)));
  EXPECT_EQ(s.triangleCount(), 1u);
  ASSERT_EQ(s.loadStats.warnings.size(), 1u);
  EXPECT_EQ(s.loadStats.warnings[0], prefix(dir) +
                                         "2 primitive(s) of points or lines skipped: "
                                         "they have no surface to trace");
}

std::string spotLightParts(Parts& p, const std::string& spot) {
  p.nodes = R"([{"mesh": 0, "children": [1]},
               {"translation": [0, 0, 3], "rotation": [-0.7071068, 0, 0, 0.7071068],
                "extensions": {"KHR_lights_punctual": {"light": 0}}}])";
  p.extra = R"(, "extensionsUsed": ["KHR_lights_punctual"], "extensions": {"KHR_lights_punctual":
      {"lights": [{"type": "spot", "intensity": 2, "spot": )" +
            spot + "}]}}";
  return gltf(p);
}

TEST(LoaderGltfStructure, SpotLightLoadsAsASpotLightDownTheNodesMinusZ) {
  ScratchDir dir;
  Parts p;
  const Scene s = loadScene(
      dir.write("t.gltf", spotLightParts(p, R"({"innerConeAngle": 0.25, "outerConeAngle": 0.5})")));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, Light::Type::Spot);
  EXPECT_TRUE(s.loadStats.warnings.empty()) << s.loadStats.warnings[0];
  EXPECT_NEAR(l.position.z, 3.0f, 1e-6f);
  // A quarter turn of -90 degrees about X takes the node's -Z to -Y.
  EXPECT_NEAR(l.direction.x, 0.0f, 1e-6f);
  EXPECT_NEAR(l.direction.y, -1.0f, 1e-6f);
  EXPECT_NEAR(l.direction.z, 0.0f, 1e-6f);
  EXPECT_NEAR(l.innerAngle, 0.25 * 180.0 / M_PI, 1e-4);
  EXPECT_NEAR(l.outerAngle, 0.5 * 180.0 / M_PI, 1e-4);
  EXPECT_TRUE(l.inverseSquare) << "KHR_lights_punctual: intensity in candela, inverse-square";
  EXPECT_EQ(l.intensity, glm::vec3(2.0f));
}

TEST(LoaderGltfStructure, SpotLightWithoutAnglesGetsTheSpecificationsDefaults) {
  ScratchDir dir;
  Parts p;
  const Scene s = loadScene(dir.write("t.gltf", spotLightParts(p, "{}")));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].innerAngle, 0.0f);
  EXPECT_NEAR(s.lights[0].outerAngle, 45.0f, 1e-4f);
}

TEST(LoaderGltfStructure, SpotConeAnglesOutOfRangeAreRefusedNamingThePath) {
  ScratchDir dir;
  const std::pair<const char*, const char*> bad[] = {
      {R"({"innerConeAngle": 0.5, "outerConeAngle": 0.25})", "spot.outerConeAngle"},
      {R"({"outerConeAngle": 1.6})", "spot.outerConeAngle"},
      {R"({"innerConeAngle": 1.7, "outerConeAngle": 1.5})", "spot.innerConeAngle"},
      {R"({"innerConeAngle": -0.1})", "spot.innerConeAngle"}};
  for (const auto& [spot, where] : bad) {
    Parts p;
    const std::filesystem::path file = dir.write("t.gltf", spotLightParts(p, spot));
    const std::string what = loadErrorMessage(file);
    EXPECT_NE(what.find(file.string()), std::string::npos) << spot << ": " << what;
    EXPECT_NE(what.find(std::string("KHR_lights_punctual.lights[0].") + where), std::string::npos)
        << spot << ": " << what;
  }
}

TEST(LoaderGltfStructure, SceneWithoutTrianglesLoadsWithAWarning) {
  ScratchDir dir;
  Parts p;
  p.nodes = R"([{}])";
  const Scene s = loadScene(dir.write("t.gltf", gltf(p)));
  EXPECT_EQ(s.triangleCount(), 0u);
  ASSERT_EQ(s.loadStats.warnings.size(), 1u);
  EXPECT_EQ(s.loadStats.warnings[0],
            prefix(dir) + "the scene has no triangles: only the background is seen");
}

TEST(LoaderGltfStructure, SparseAccessorReplacesTheElementsItNames) {
  ScratchDir dir;
  Parts p;
  p.position = R"("bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
      "sparse": {"count": 1, "indices": {"bufferView": 2, "componentType": 5125},
                 "values": {"bufferView": 3}})";
  const Scene s = loadScene(dir.write("t.gltf", gltf(p)));
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_TRUE(s.loadStats.warnings.empty());
  EXPECT_EQ(s.meshes[0].positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 2, 0)) << "the sparse value was not applied";
}

TEST(LoaderGltfStructure, SparseAccessorWithoutBufferViewStartsFromZeros) {
  ScratchDir dir;
  Parts p;
  // Zeros, then vertex 2 = (0, 2, 0): a degenerate triangle, so degenerates are kept.
  p.position = R"("componentType": 5126, "count": 3, "type": "VEC3",
      "sparse": {"count": 1, "indices": {"bufferView": 2, "componentType": 5125},
                 "values": {"bufferView": 3}})";
  LoadOptions keep;
  keep.keepDegenerate = true;
  const Scene s = loadScene(dir.write("t.gltf", gltf(p)), keep);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(0, 0, 0));
  EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 2, 0));
}

TEST(LoaderGltfStructure, SparseIndexOutOfRangeIsRefused) {
  ScratchDir dir;
  Parts p;
  p.position = R"("bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3",
      "sparse": {"count": 1, "indices": {"bufferView": 2, "componentType": 5125},
                 "values": {"bufferView": 3}})";
  const std::string msg = errorOf(dir, p);
  EXPECT_NE(msg.find("sparse index 2 out of range (2 elements)"), std::string::npos) << msg;
}

TEST(LoaderGltfStructure, GlbWithAnotherVersionIsRefused) {
  ScratchDir dir;
  std::string glb = "glTF";
  const std::uint32_t header[2] = {1, 20};
  glb.append(reinterpret_cast<const char*>(header), sizeof header);
  glb.append(8, '\0');
  const auto file = dir.write("t.glb", glb);
  EXPECT_EQ(loadErrorMessage(file), file.string() + ": GLB header: version 1, expected 2");
}

TEST(LoaderGltfStructure, GlbJsonChunkIsChecked) {
  ScratchDir dir;
  Parts p;
  p.primitives = "{}";
  std::string json = gltf(p);
  json.append((4 - json.size() % 4) % 4, ' ');
  const std::uint32_t length = std::uint32_t(20 + json.size());
  const std::uint32_t words[4] = {2, length, std::uint32_t(json.size()), 0x4E4F534A};
  std::string glb = "glTF";
  glb.append(reinterpret_cast<const char*>(words), sizeof words);
  glb += json;
  const auto file = dir.write("t.glb", glb);
  EXPECT_EQ(loadErrorMessage(file),
            file.string() + ": meshes[0].primitives: expected an array, got an object");
}

}  // namespace
}  // namespace kdtrace
