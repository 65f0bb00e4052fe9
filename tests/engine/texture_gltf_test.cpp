// glTF textures: the base colour texture reads the UV set its texCoord names, and a
// metallicRoughnessTexture sets the Phong mapping's metallic and roughness (by its mean).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "kdtrace/image_io.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

float srgbDecode(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

/// Three positions, then TEXCOORD_0 (all zero) and TEXCOORD_1 (distinct values).
std::string buffer() {
  const float data[] = {0,    0,    0,    1,    0,    0,   0, 1, 0,  // POSITION
                        0,    0,    0,    0,    0,    0,             // TEXCOORD_0
                        0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  std::string bytes(sizeof data, '\0');
  std::memcpy(bytes.data(), data, sizeof data);
  return bytes;
}

std::string gltf(const std::string& material) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "TEXCOORD_1": 2},
                                "material": 0}]}],
    "materials": [)" +
         material + R"(],
    "textures": [{"source": 0}, {"source": 1}],
    "images": [{"uri": "base.png"}, {"uri": "mr.png"}],
    "buffers": [{"byteLength": 84, "uri": "tri.bin"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}]})";
}

void writeFixtures(const ScratchDir& dir) {
  dir.write("tri.bin", buffer());
  Image base;
  base.width = base.height = 1;
  base.rgb = {glm::vec3(0.5f)};
  writeImage(dir.path() / "base.png", base);
  // Stored bytes: green (roughness) 128 and 64 → mean 96; blue (metallic) 64 and 0 → mean 32.
  Image mr;
  mr.width = 2;
  mr.height = 1;
  mr.rgb = {{0.0f, srgbDecode(128 / 255.0f), srgbDecode(64 / 255.0f)},
            {0.0f, srgbDecode(64 / 255.0f), 0.0f}};
  writeImage(dir.path() / "mr.png", mr);
}

TEST(TextureGltf, BaseColourTextureReadsItsTexCoordSet) {
  ScratchDir dir;
  writeFixtures(dir);
  const auto file =
      dir.write("uv1.gltf", gltf(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
      "texCoord": 1}, "metallicFactor": 0}})"));
  const Scene s = loadScene(file);
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].uvs.size(), 3u);
  // TEXCOORD_1 with glTF's v flipped (v = 0 is the top row there, v = 1 here).
  EXPECT_NEAR(s.meshes[0].uvs[0].x, 0.1f, 1e-6f);
  EXPECT_NEAR(s.meshes[0].uvs[0].y, 0.8f, 1e-6f);
  EXPECT_NEAR(s.meshes[0].uvs[2].x, 0.5f, 1e-6f);
  const auto uv0 = dir.write(
      "uv0.gltf",
      gltf(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0}})"));
  EXPECT_EQ(loadScene(uv0).meshes[0].uvs[2], glm::vec2(0.0f, 1.0f)) << "texCoord 0 by default";
}

TEST(TextureGltf, MetallicRoughnessTextureScalesTheFactorsByItsMean) {
  ScratchDir dir;
  writeFixtures(dir);
  const auto file = dir.write("mr.gltf", gltf(R"({"pbrMetallicRoughness": {"baseColorTexture":
      {"index": 0}, "metallicRoughnessTexture": {"index": 1}}})"));
  const Scene s = loadScene(file);
  const Material& m = s.materials.at(std::size_t(s.meshes.at(0).material));
  const float metallic = 32.0f / 255.0f;  // factor 1 (glTF's default) × mean blue
  // kd = baseColorFactor (1) · (1 - metallic): the texture then multiplies kd.
  EXPECT_NEAR(m.kd.x, 1.0f - metallic, 1e-3f) << "metallic " << metallic;
  EXPECT_NEAR(m.ks.x, 0.04f + (1.0f - 0.04f) * metallic, 1e-3f);
  EXPECT_GE(m.diffuseTexture, 0);
  const auto noTexture = dir.write(
      "metal.gltf", gltf(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})"));
  const Scene metal = loadScene(noTexture);
  EXPECT_EQ(metal.materials.at(std::size_t(metal.meshes.at(0).material)).kd, glm::vec3(0.0f))
      << "without the texture, metallicFactor 1 is pure metal";
}

// On the team's assets; compiled only where they were found (tests/CMakeLists.txt).
#if KDTRACE_HAVE_ASSETS
TEST(TextureGltf, DamagedHelmetIsTexturedAndNotPureMetal) {
  const auto helmet = testing::assetsDir() / "gltf/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(helmet)) GTEST_SKIP() << "no " << helmet;
  const Scene s = loadScene(helmet);
  const Material& m = s.materials.at(std::size_t(s.meshes.at(0).material));
  EXPECT_GE(m.diffuseTexture, 0);
  EXPECT_GT(m.kd.x, 0.2f) << "the base colour texture must show";
  EXPECT_LT(m.ks.x, 1.0f);
}
#endif

}  // namespace
}  // namespace kdtrace
