// glTF 2.0 loading: the team's sample assets, node transforms, cameras, lights, PBR -> Phong,
// embedded images, and files that try to read outside their folder.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::assetsDir;
using testing::base64;
using testing::expectInputError;
using testing::ScratchDir;

template <typename T>
void append(std::vector<unsigned char>& out, std::initializer_list<T> values) {
  // resize + memcpy rather than insert: GCC 12 reports a false stringop-overflow on the latter.
  const std::size_t at = out.size();
  out.resize(at + values.size() * sizeof(T));
  std::memcpy(out.data() + at, values.begin(), values.size() * sizeof(T));
}

/// One triangle (0,0,0) (1,0,0) (0,1,0) with uint16 indices, as 44 bytes: 36 of positions, 6 of
/// indices and 2 of padding.
std::vector<unsigned char> triangleBuffer() {
  std::vector<unsigned char> b;
  append<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  append<std::uint16_t>(b, {0, 1, 2, 0});
  return b;
}

/// A glTF file around triangleBuffer(). `nodes`, `extra` (more top-level members, each with a
/// leading comma) and the buffer URI can be replaced.
std::string triangleGltf(const std::string& nodes = R"([{"mesh": 0}])",
                         const std::string& extra = "", const std::string& uri = "",
                         int positionCount = 3, const std::string& material = "") {
  const std::string bufferUri =
      uri.empty() ? "data:application/octet-stream;base64," + base64(triangleBuffer()) : uri;
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": )" +
         nodes + R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)" +
         material + R"(}]}],
    "buffers": [{"byteLength": 44, "uri": ")" +
         bufferUri + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
         std::to_string(positionCount) + R"(, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}])" +
         extra + "}";
}

// On the team's assets; compiled only where they were found (tests/CMakeLists.txt).
#if KDTRACE_HAVE_ASSETS
TEST(LoaderGltf, SampleAssetsHaveTheirTriangleCounts) {
  const std::pair<const char*, std::size_t> assets[] = {
      {"gltf/BoxTextured/BoxTextured.gltf", 12},
      {"gltf/Cube/Cube.gltf", 12},
      {"gltf/DamagedHelmet/DamagedHelmet.glb", 15452},
      {"gltf/Suzanne/Suzanne.gltf", 3936},
      {"gltf/chinesedragon.gltf", 100960},
      {"gltf/teapot.gltf", 9128}};
  int found = 0;
  for (const auto& [path, triangles] : assets) {
    const auto file = assetsDir() / path;
    if (!std::filesystem::exists(file)) continue;
    ++found;
    const Scene s = loadScene(file, LoadOptions{.keepDegenerate = true});
    EXPECT_EQ(s.triangleCount(), triangles) << file;
    EXPECT_FALSE(s.lights.empty()) << file << ": a default light is added";
    const glm::vec3 view = s.camera.lookAt - s.camera.position;
    EXPECT_GT(glm::length(view), 0.0f) << file;
  }
  if (found == 0) GTEST_SKIP() << "no glTF assets under " << assetsDir();
}

TEST(LoaderGltf, BaseColourTexturesComeFromFilesAndEmbeddedImages) {
  const auto box = assetsDir() / "gltf/BoxTextured/BoxTextured.gltf";
  const auto helmet = assetsDir() / "gltf/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(box) || !std::filesystem::exists(helmet))
    GTEST_SKIP() << "glTF assets missing under " << assetsDir();
  const Scene b = loadScene(box);
  ASSERT_EQ(b.textures.size(), 1u);
  EXPECT_GT(b.textures[0].width, 0);
  EXPECT_EQ(b.materials.at(std::size_t(b.meshes.at(0).material)).diffuseTexture, 0);
  EXPECT_EQ(b.meshes[0].uvs.size(), b.meshes[0].positions.size());
  const Scene h = loadScene(helmet);  // images in bufferViews of the .glb
  // Base colour, normal and emissive maps (metallic-roughness is reduced to its means).
  ASSERT_EQ(h.textures.size(), 3u);
  const Material& m = h.materials.at(std::size_t(h.meshes.at(0).material));
  ASSERT_GE(m.diffuseTexture, 0);
  const Texture& base = h.textures.at(std::size_t(m.diffuseTexture));
  EXPECT_EQ(base.width, 2048);
  EXPECT_EQ(base.texels.size(), std::size_t(2048) * 2048);
}
#endif

TEST(LoaderGltf, UrisLeavingTheFolderAreRefused) {
  ScratchDir dir;
  dir.write("secret.bin", std::string(44, '\0'));
  dir.write("model/inside.bin", std::string(44, '\0'));
  EXPECT_NO_THROW(
      loadScene(dir.write("model/ok.gltf", triangleGltf(R"([{"mesh": 0}])", "", "inside.bin"))));
  expectInputError(
      dir.write("model/up.gltf", triangleGltf(R"([{"mesh": 0}])", "", "../secret.bin")),
      {"../secret.bin", "escapes"});
  expectInputError(
      dir.write("model/deep.gltf", triangleGltf(R"([{"mesh": 0}])", "", "sub/../../secret.bin")),
      {"escapes"});
  expectInputError(dir.write("model/etc.gltf", triangleGltf(R"([{"mesh": 0}])", "",
                                                            "../../../../../../etc/hostname")),
                   {"escapes"});
  expectInputError(
      dir.write("model/abs.gltf", triangleGltf(R"([{"mesh": 0}])", "", "/etc/hostname")),
      {"absolute"});
  expectInputError(dir.write("model/http.gltf",
                             triangleGltf(R"([{"mesh": 0}])", "", "http://example.com/a.bin")),
                   {"scheme"});
  // tinygltf only warns when an image cannot be read; the guard still fails the load.
  expectInputError(
      dir.write("model/image.gltf",
                triangleGltf(R"([{"mesh": 0}])", R"(, "images": [{"uri": "../secret.png"}])")),
      {"../secret.png", "escapes"});
}

TEST(LoaderGltf, AccessorRunningPastItsBufferViewIsAnInputError) {
  ScratchDir dir;
  expectInputError(dir.write("long.gltf", triangleGltf(R"([{"mesh": 0}])", "", "", 4)),
                   {"POSITION", "run past the end"});
  expectInputError(dir.write("nodes.gltf", triangleGltf(R"([{"mesh": 0, "children": [0]}])")),
                   {"cycle"});
}

TEST(LoaderGltf, RandomAccessorRangesLoadOrThrowInputError) {
  // Every offset, length, stride and count a file may claim is checked before bytes are read: any
  // combination either loads (with every index in range) or is an InputError, never a crash (this
  // is the test to run under AddressSanitizer).
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> small(0, 60), coin(0, 2);
  // Each field keeps its valid value two times in three, so that some files are valid.
  const auto pick = [&](int valid) { return std::to_string(coin(rng) ? valid : small(rng)); };
  const int indexTypes[4] = {5121, 5123, 5125, 5126};
  ScratchDir dir;
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::string json =
        R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,)" +
        base64(triangleBuffer()) + R"("}],
        "bufferViews": [{"buffer": 0, "byteOffset": )" +
        pick(0) + R"(, "byteLength": )" + pick(36) + R"(, "byteStride": )" +
        std::to_string(4 * (small(rng) / 4) + 12) + R"(},
          {"buffer": 0, "byteOffset": )" +
        pick(36) + R"(, "byteLength": )" + pick(6) + R"(}],
        "accessors": [{"bufferView": 0, "byteOffset": )" +
        pick(0) + R"(, "componentType": 5126, "count": )" + pick(3) +
        R"(, "type": "VEC3"}, {"bufferView": 1, "byteOffset": )" + pick(0) +
        R"(, "componentType": )" + std::to_string(coin(rng) ? 5123 : indexTypes[coin(rng)]) +
        R"(, "count": )" + pick(3) + R"(, "type": "SCALAR"}]})";
    try {
      const Scene s = loadScene(dir.write("r.gltf", json), LoadOptions{.keepDegenerate = true});
      for (const Mesh& m : s.meshes)
        for (const glm::uvec3& t : m.triangles)
          ASSERT_TRUE(t.x < m.positions.size() && t.y < m.positions.size() &&
                      t.z < m.positions.size())
              << json;
      ++loaded;
    } catch (const InputError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << json;
    }
  }
  EXPECT_GT(loaded, 0) << "the generator should also make valid files";
  EXPECT_GT(rejected, 0);
}

TEST(LoaderGltf, NodeTransformsComposeParentFirst) {
  ScratchDir dir;
  // Root: translate x by 10; child: scale 2 then rotate 90° about Z (quaternion), with the mesh.
  const std::string nodes =
      R"([{"translation": [10, 0, 0], "children": [1]},
          {"mesh": 0, "scale": [2, 2, 2], "rotation": [0, 0, 0.7071068, 0.7071068]}])";
  const Scene s = loadScene(dir.write("tree.gltf", triangleGltf(nodes)));
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  const glm::vec3 want[3] = {{10, 0, 0}, {10, 2, 0}, {8, 0, 0}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(m.positions[std::size_t(i)][k], want[i][k], 1e-5f) << "vertex " << i;
  EXPECT_EQ(s.loadStats.normalsComputed, 1u) << "the triangle has no NORMAL";
  EXPECT_NEAR(m.normals[0].z, 1.0f, 1e-5f);

  const std::string matrix = R"([{"mesh": 0, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,-3,1]}])";
  const Scene t = loadScene(dir.write("matrix.gltf", triangleGltf(matrix)));
  EXPECT_NEAR(t.meshes[0].positions[1].z, -3.0f, 1e-6f) << "column-major translation";
}

TEST(LoaderGltf, CameraAndPunctualLightsAreRead) {
  ScratchDir dir;
  const std::string nodes = R"([{"mesh": 0, "children": [1, 2, 3]},
      {"camera": 0, "translation": [0, 0, 5]},
      {"translation": [1, 2, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
      {"rotation": [-0.7071068, 0, 0, 0.7071068], "extensions": {"KHR_lights_punctual": {"light": 1}}}])";
  const std::string extra = R"(, "cameras": [{"type": "perspective",
      "perspective": {"yfov": 0.7853982, "aspectRatio": 2.0, "znear": 0.1}}],
      "extensionsUsed": ["KHR_lights_punctual"],
      "extensions": {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 0.5, 0.25], "intensity": 4},
        {"type": "directional", "intensity": 2}]}})";
  const Scene s = loadScene(dir.write("lit.gltf", triangleGltf(nodes, extra)));
  EXPECT_NEAR(s.camera.fovY, 45.0f, 1e-4f);
  EXPECT_EQ(s.camera.position, glm::vec3(0, 0, 5));
  EXPECT_NEAR(s.camera.lookAt.z, 4.0f, 1e-6f) << "looks down -Z";
  EXPECT_EQ(s.camera.width, 2 * s.camera.height);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, Light::Type::Point);
  EXPECT_TRUE(s.lights[0].inverseSquare);
  EXPECT_EQ(s.lights[0].position, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.lights[0].intensity, glm::vec3(4, 2, 1));
  EXPECT_EQ(s.lights[1].type, Light::Type::Directional);
  EXPECT_NEAR(s.lights[1].direction.y, -1.0f, 1e-5f) << "-Z turned -90° about X points down";
}

TEST(LoaderGltf, PbrMapsToPhongAndExtrasOverride) {
  ScratchDir dir;
  const std::string extra = R"(, "materials": [
      {"name": "plastic", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1],
                                                  "metallicFactor": 0, "roughnessFactor": 0.5}},
      {"name": "gold", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.8, 0.3, 1],
                                               "metallicFactor": 1, "roughnessFactor": 0},
       "extras": {"kd": [0.1, 0.2, 0.3], "shininess": 7, "ior": 2, "note": "ignored"}}])";
  const Scene a = loadScene(
      dir.write("a.gltf", triangleGltf(R"([{"mesh": 0}])", extra, "", 3, R"(, "material": 0)")));
  const Material& plastic = a.materials.at(std::size_t(a.meshes.at(0).material));
  EXPECT_EQ(plastic.name, "plastic");
  EXPECT_EQ(plastic.kd, glm::vec3(0.5f, 0.25f, 1.0f)) << "dielectric: kd = base colour";
  EXPECT_EQ(plastic.ks, glm::vec3(0.04f));
  EXPECT_EQ(plastic.kr, glm::vec3(0.0f));
  EXPECT_NEAR(plastic.shininess, 2.0f / (0.25f * 0.25f) - 2.0f, 1e-3f)
      << "alpha = roughness^2 = 0.25";
  const Scene b = loadScene(
      dir.write("b.gltf", triangleGltf(R"([{"mesh": 0}])", extra, "", 3, R"(, "material": 1)")));
  const Material& gold = b.materials.at(std::size_t(b.meshes.at(0).material));
  EXPECT_EQ(gold.kd, glm::vec3(0.1f, 0.2f, 0.3f)) << "extras override";
  EXPECT_FLOAT_EQ(gold.shininess, 7.0f);
  EXPECT_FLOAT_EQ(gold.ior, 2.0f);
  EXPECT_EQ(gold.ks, glm::vec3(1, 0.8f, 0.3f)) << "metal: ks = base colour";
  EXPECT_EQ(gold.kr, glm::vec3(1, 0.8f, 0.3f)) << "smooth metal mirrors";
}

TEST(LoaderGltf, TransmissionMaterialIsAFresnelDielectricAndExtrasSetTheGlassOptions) {
  ScratchDir dir;
  const std::string extra = R"(, "extensionsUsed": ["KHR_materials_transmission"], "materials": [
      {"pbrMetallicRoughness": {"metallicFactor": 0},
       "extensions": {"KHR_materials_transmission": {"transmissionFactor": 0.75}}},
      {"pbrMetallicRoughness": {"metallicFactor": 0},
       "extras": {"fresnel": true, "transmissive_shadows": true}},
      {"extras": {"fresnel": 1}}])";
  const auto material = [&](int i) {
    const Scene s =
        loadScene(dir.write("m.gltf", triangleGltf(R"([{"mesh": 0}])", extra, "", 3,
                                                   R"(, "material": )" + std::to_string(i))));
    return s.materials.at(std::size_t(s.meshes.at(0).material));
  };
  const Material glass = material(0);
  EXPECT_TRUE(glass.fresnel) << "on for glTF transmission materials";
  EXPECT_FALSE(glass.transmissiveShadows);
  EXPECT_EQ(glass.kt, glm::vec3(0.75f));
  EXPECT_EQ(glass.kr, glm::vec3(0.75f)) << "the dielectric reflects, weighted by F";
  const Material opaque = material(1);
  EXPECT_TRUE(opaque.fresnel && opaque.transmissiveShadows) << "extras set both";
  EXPECT_NE(
      testing::loadErrorMessage(
          dir.write("m.gltf", triangleGltf(R"([{"mesh": 0}])", extra, "", 3, R"(, "material": 2)")))
          .find("materials[2].extras.fresnel: expected true or false"),
      std::string::npos);
}

TEST(LoaderGltf, EmbeddedImageIsDecodedFromSrgbToLinear) {
  // A 2x1 24-bit BMP: left pixel (255, 128, 0), right pixel (0, 0, 255), stored as BGR.
  std::vector<unsigned char> bmp = {'B', 'M'};
  append<std::uint32_t>(bmp, {62, 0, 54, 40});
  append<std::int32_t>(bmp, {2, 1});
  append<std::uint16_t>(bmp, {1, 24});
  append<std::uint32_t>(bmp, {0, 8, 2835, 2835, 0, 0});
  for (unsigned char c : {0, 128, 255, 255, 0, 0, 0, 0}) bmp.push_back(c);  // row padded to 8
  const std::string extra =
      R"(, "materials": [{"pbrMetallicRoughness": {"metallicFactor": 0,
          "baseColorTexture": {"index": 0}}}], "textures": [{"source": 0, "sampler": 0}],
         "samplers": [{"wrapS": 33071, "wrapT": 33648}],
         "images": [{"uri": "data:image/bmp;base64,)" +
      base64(bmp) + R"("}])";
  ScratchDir dir;
  const Scene s = loadScene(
      dir.write("img.gltf", triangleGltf(R"([{"mesh": 0}])", extra, "", 3, R"(, "material": 0)")));
  ASSERT_EQ(s.textures.size(), 1u);
  const Texture& t = s.textures[0];
  ASSERT_EQ(t.width, 2);
  ASSERT_EQ(t.height, 1);
  EXPECT_NEAR(t.texels[0].r, 1.0f, 1e-6f);
  EXPECT_NEAR(t.texels[0].g, 0.2158605f, 1e-5f) << "sRGB 128 is linear 0.2159";
  EXPECT_NEAR(t.texels[0].b, 0.0f, 1e-6f);
  EXPECT_NEAR(t.texels[1].b, 1.0f, 1e-6f);
  EXPECT_EQ(t.wrapS, Texture::Wrap::ClampToEdge);
  EXPECT_EQ(t.wrapT, Texture::Wrap::MirroredRepeat);
}

TEST(LoaderGltf, EmbeddedImageClaimingAbsurdSizeIsRefusedBeforeDecoding) {
  // A BMP header claiming 40000 x 40000 (4.8 GB decoded) with no pixels behind it.
  std::vector<unsigned char> bmp = {'B', 'M'};
  append<std::uint32_t>(bmp, {62, 0, 54, 40});
  append<std::int32_t>(bmp, {40000, 40000});
  append<std::uint16_t>(bmp, {1, 24});
  append<std::uint32_t>(bmp, {0, 8, 2835, 2835, 0, 0});
  const std::string extra =
      R"(, "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
         "textures": [{"source": 0}], "images": [{"uri": "data:image/bmp;base64,)" +
      base64(bmp) + R"("}])";
  ScratchDir dir;
  expectInputError(
      dir.write("big.gltf", triangleGltf(R"([{"mesh": 0}])", extra, "", 3, R"(, "material": 0)")),
      {"images[0]", "2^28 pixels"});
}

TEST(LoaderGltf, MeshReferencedFromJsonTakesTheObjectsMaterialAndTransform) {
  ScratchDir dir;
  dir.write("tri.gltf", triangleGltf());
  const auto file = dir.write("scene.json", R"({
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov_y": 45},
    "materials": {"blue": {"kd": [0, 0, 1]}},
    "objects": [{"mesh": "tri.gltf", "material": "blue", "transform": {"translate": [0, 0, 2]}}]})");
  const Scene s = loadScene(file);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.materials.at(std::size_t(s.meshes[0].material)).name, "blue");
  EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 1, 2));
  EXPECT_TRUE(s.lights.empty()) << "a JSON scene gets no default light";
}

}  // namespace
}  // namespace kdtrace
