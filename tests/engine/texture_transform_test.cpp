// glTF texture maps: KHR_texture_transform on every texture read, normal and emissive maps, and
// the uv set each reads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "kdtrace/image_io.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"
#include "scene/gltf_convert.h"
#include "shading/texture_sampling.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

/// uv in Texture's convention from glTF's, and back (v = 1 - v both ways).
glm::vec2 flipV(glm::vec2 uv) {
  return {uv.x, 1.0f - uv.y};
}

/// Where KHR_texture_transform sends glTF uv `p`, computed by the matrix in our convention.
glm::vec2 sendGltf(glm::vec2 offset, float rotation, glm::vec2 scale, glm::vec2 p) {
  return flipV(transformUv(uvTransformFromGltf(offset, rotation, scale), flipV(p)));
}

void expectNear(glm::vec2 got, glm::vec2 want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-6f) << what << ": got (" << got.x << ", " << got.y << ")";
  EXPECT_NEAR(got.y, want.y, 1e-6f) << what << ": got (" << got.x << ", " << got.y << ")";
}

TEST(TextureTransform, OffsetRotationAndScaleMatchTheExtensionsClosedForms) {
  const float quarter = std::numbers::pi_v<float> / 2.0f;
  // Offset adds; scale multiplies; a quarter turn maps (x, y) to (-y, x) (the README's matrix).
  expectNear(sendGltf({0.25f, 0.5f}, 0.0f, {1, 1}, {0.1f, 0.3f}), {0.35f, 0.8f}, "offset");
  expectNear(sendGltf({0, 0}, 0.0f, {2, 3}, {0.1f, 0.2f}), {0.2f, 0.6f}, "scale");
  expectNear(sendGltf({0, 0}, quarter, {1, 1}, {1.0f, 0.0f}), {0.0f, 1.0f}, "rotation of +u");
  expectNear(sendGltf({0, 0}, quarter, {1, 1}, {0.0f, 0.5f}), {-0.5f, 0.0f}, "rotation of +v");
  // T · R · S: scale first, then rotate, then offset.
  expectNear(sendGltf({1, 0}, quarter, {2, 2}, {0.5f, 0.25f}), {0.5f, 1.0f}, "all three");
  // The same in Texture's own convention, written out: glTF (0.1, 0.3) is our (0.1, 0.7).
  expectNear(transformUv(uvTransformFromGltf({0.25f, 0.5f}, 0.0f, {1, 1}), {0.1f, 0.7f}),
             {0.35f, 0.2f}, "offset, our convention");
}

TEST(TextureTransform, TheIdentityLeavesUvBitForBit) {
  const glm::mat3 id = uvTransformFromGltf({0, 0}, 0.0f, {1, 1});
  EXPECT_EQ(id, glm::mat3(1.0f));
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> any(-100.0f, 100.0f);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec2 uv(any(rng), any(rng));
    ASSERT_EQ(transformUv(glm::mat3(1.0f), uv), uv) << "seed 11, sample " << i;
  }
}

/// A triangle with TEXCOORD_0 and TEXCOORD_1; material `material`; images a.png and b.png.
std::string gltf(const std::string& material, const std::string& extra = "") {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "TEXCOORD_1": 2},
                                "material": 0}]}],
    "materials": [)" +
         material + R"(],
    "textures": [{"source": 0}, {"source": 1}],
    "images": [{"uri": "a.png"}, {"uri": "b.png"}],
    "buffers": [{"byteLength": 84, "uri": "tri.bin"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}])" +
         extra + "}";
}

float srgbDecode(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

void writeFixtures(const ScratchDir& dir) {
  const float data[] = {0,    0,    0,    1,    0,    0,   0, 1, 0,  // POSITION
                        0,    0,    1,    0,    0,    1,             // TEXCOORD_0
                        0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};         // TEXCOORD_1
  std::string bytes(sizeof data, '\0');
  std::memcpy(bytes.data(), data, sizeof data);
  dir.write("tri.bin", bytes);
  // Stored bytes 128, 64, 255 in both images.
  Image img;
  img.width = img.height = 1;
  img.rgb = {{srgbDecode(128 / 255.0f), srgbDecode(64 / 255.0f), 1.0f}};
  writeImage(dir.path() / "a.png", img);
  writeImage(dir.path() / "b.png", img);
}

const char* kTransformA =
    R"("extensions": {"KHR_texture_transform": {"offset": [0.5, 0.25], "rotation": 0.3,
       "scale": [2, 4]}})";

TEST(TextureTransform, IsReadOnTheBaseColourNormalAndEmissiveTextures) {
  ScratchDir dir;
  writeFixtures(dir);
  const std::string material = std::string(R"({"pbrMetallicRoughness": {"baseColorTexture":
      {"index": 0, )") + kTransformA +
                               R"(}, "metallicFactor": 0},
      "normalTexture": {"index": 1, "scale": 0.5, "extensions": {"KHR_texture_transform":
        {"rotation": 1.0}}},
      "emissiveFactor": [1, 0.5, 0.25], "emissiveTexture": {"index": 0, "extensions":
        {"KHR_texture_transform": {"scale": [3, 3]}}},
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})";
  const auto file = dir.write("maps.gltf", gltf(material, R"(, "extensionsUsed":
      ["KHR_texture_transform", "KHR_materials_emissive_strength"])"));
  const Scene s = loadScene(file);
  EXPECT_TRUE(s.loadStats.warnings.empty()) << s.loadStats.warnings.front();
  const Material& m = s.materials.at(std::size_t(s.meshes.at(0).material));
  EXPECT_EQ(m.diffuseUvTransform, uvTransformFromGltf({0.5f, 0.25f}, 0.3f, {2, 4}));
  EXPECT_EQ(m.normalUvTransform, uvTransformFromGltf({0, 0}, 1.0f, {1, 1}));
  EXPECT_EQ(m.emissiveUvTransform, uvTransformFromGltf({0, 0}, 0.0f, {3, 3}));
  EXPECT_EQ(m.normalScale, 0.5f);
  EXPECT_EQ(m.ke, glm::vec3(4.0f, 2.0f, 1.0f)) << "emissiveFactor × emissiveStrength";
  ASSERT_GE(m.normalTexture, 0);
  ASSERT_GE(m.emissiveTexture, 0);
  // The normal map holds data (stored / 255), the colour maps decoded sRGB.
  const Texture& normal = s.textures.at(std::size_t(m.normalTexture));
  EXPECT_TRUE(normal.linear);
  EXPECT_NEAR(normal.texels[0].x, 128 / 255.0f, 1e-6f);
  EXPECT_NEAR(normal.texels[0].y, 64 / 255.0f, 1e-6f);
  const Texture& emissive = s.textures.at(std::size_t(m.emissiveTexture));
  EXPECT_FALSE(emissive.linear);
  EXPECT_NEAR(emissive.texels[0].x, srgbDecode(128 / 255.0f), 1e-6f);
  // The normal-mapped mesh got tangents (computed: the file has none), one per vertex.
  EXPECT_EQ(s.meshes[0].tangents.size(), s.meshes[0].positions.size());
}

TEST(TextureTransform, ItsTexCoordChoosesTheUvSet) {
  ScratchDir dir;
  writeFixtures(dir);
  const auto file = dir.write("uv1.gltf", gltf(R"({"pbrMetallicRoughness": {"baseColorTexture":
      {"index": 0, "texCoord": 0, "extensions": {"KHR_texture_transform": {"texCoord": 1}}},
      "metallicFactor": 0}})"));
  const Scene s = loadScene(file);
  ASSERT_EQ(s.meshes.at(0).uvs.size(), 3u);
  EXPECT_NEAR(s.meshes[0].uvs[0].x, 0.1f, 1e-6f) << "TEXCOORD_1, not TEXCOORD_0";
  EXPECT_NEAR(s.meshes[0].uvs[0].y, 0.8f, 1e-6f);
}

TEST(TextureTransform, ATexCoordTheMeshLacksIsRefusedNamingTheFile) {
  ScratchDir dir;
  writeFixtures(dir);
  const auto file = dir.write("uv2.gltf", gltf(R"({"normalTexture": {"index": 1,
      "texCoord": 2}})"));
  testing::expectInputError(file, {"TEXCOORD_2", "lacks"});
  const auto mixed = dir.write("mixed.gltf", gltf(R"({"normalTexture": {"index": 1,
      "texCoord": 1}, "emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0}})"));
  testing::expectInputError(mixed, {"TEXCOORD_0", "TEXCOORD_1", "one uv set per material"});
}

TEST(TextureTransform, ANormalTextureNamingAMissingFileIsRefusedNamingIt) {
  ScratchDir dir;
  writeFixtures(dir);
  std::string text = gltf(R"({"normalTexture": {"index": 1}})");
  text.replace(text.find("b.png"), 5, "gone.png");
  const auto file = dir.write("gone.gltf", text);
  testing::expectInputError(file, {"gone.png"});
}

/// A triangle with POSITION, TEXCOORD_0 and TANGENT `t` at every vertex, at a node with `node`.
std::string tangentGltf(const ScratchDir& dir, glm::vec4 t, const std::string& node) {
  const float data[] = {0, 0,   0,   1,   0,   0,   0,   1,   0,   0,   0,   1,   0,  0,
                        1, t.x, t.y, t.z, t.w, t.x, t.y, t.z, t.w, t.x, t.y, t.z, t.w};
  std::string bytes(sizeof data, '\0');
  std::memcpy(bytes.data(), data, sizeof data);
  dir.write("tan.bin", bytes);
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0)" +
         node + R"(}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "TANGENT": 2},
                                "material": 0}]}],
    "materials": [{"normalTexture": {"index": 0}}],
    "textures": [{"source": 0}], "images": [{"uri": "a.png"}],
    "buffers": [{"byteLength": 108, "uri": "tan.bin"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 48}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"}]})";
}

TEST(TextureTransform, GltfTangentsAreKeptAndAMirroringNodeFlipsTheirHandedness) {
  ScratchDir dir;
  writeFixtures(dir);
  const glm::vec4 t(0.0f, 1.0f, 0.0f, -1.0f);  // not what uvs would give: +u runs along +x
  const Scene plain = loadScene(dir.write("t.gltf", tangentGltf(dir, t, "")));
  ASSERT_EQ(plain.meshes.at(0).tangents.size(), 3u);
  for (const glm::vec4& got : plain.meshes[0].tangents) EXPECT_EQ(got, t) << "kept as written";
  const Scene mirrored =
      loadScene(dir.write("m.gltf", tangentGltf(dir, t, R"(, "scale": [-1, 1, 1])")));
  for (const glm::vec4& got : mirrored.meshes.at(0).tangents)
    EXPECT_EQ(got, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)) << "w flipped by the mirror";
  const Scene zero = loadScene(dir.write("z.gltf", tangentGltf(dir, glm::vec4(0.0f), "")));
  ASSERT_EQ(zero.loadStats.warnings.size(), 1u);
  EXPECT_NE(zero.loadStats.warnings[0].find("TANGENT"), std::string::npos)
      << zero.loadStats.warnings[0];
  for (const glm::vec4& got : zero.meshes.at(0).tangents)  // computed from uvs: +u along +x
    EXPECT_NEAR(glm::distance(glm::vec3(got), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace kdtrace
