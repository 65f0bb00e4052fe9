// The JSON scene format: every field read as written, and every kind of bad input rejected with a
// message that names the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::dataDir;
using testing::expectInputError;
using testing::ScratchDir;

void expectVec(glm::vec3 got, glm::vec3 want, const char* what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-5f) << what << "[" << i << "]";
}

/// Axis-aligned bounds of the vertices the mesh's triangles use.
std::pair<glm::vec3, glm::vec3> bounds(const Mesh& m) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::uvec3& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      lo = glm::min(lo, m.positions[t[k]]);
      hi = glm::max(hi, m.positions[t[k]]);
    }
  return {lo, hi};
}

TEST(LoaderJson, ReadsEveryFieldAsWritten) {
  const Scene s = loadScene(dataDir() / "scene_full.json");
  expectVec(s.camera.position, {0, 1, 5}, "camera.position");
  expectVec(s.camera.lookAt, {0, 0.5f, 0}, "camera.look_at");
  expectVec(s.camera.up, {0, 1, 0}, "camera.up");
  EXPECT_FLOAT_EQ(s.camera.fovY, 50.0f);
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_EQ(s.camera.height, 200);
  expectVec(s.ambient, {0.05f, 0.06f, 0.07f}, "ambient");
  expectVec(s.background, {0.1f, 0.2f, 0.3f}, "background");

  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, Light::Type::Point);
  expectVec(s.lights[0].position, {2, 4, 3}, "lights[0].position");
  expectVec(s.lights[0].intensity, {10, 9, 8}, "lights[0].intensity");
  EXPECT_TRUE(s.lights[0].inverseSquare);
  EXPECT_EQ(s.lights[1].type, Light::Type::Directional);
  expectVec(s.lights[1].direction, {0, -1, 0}, "lights[1].direction (normalised)");
  expectVec(s.lights[1].intensity, glm::vec3(0.5f), "lights[1].intensity (grey)");
  EXPECT_FALSE(s.lights[1].inverseSquare);

  // "default" replaces material 0; "red" and the OBJ's two MTL materials follow.
  ASSERT_EQ(s.materials.size(), 4u);
  expectVec(s.materials[0].kd, glm::vec3(0.5f), "materials.default.kd");
  const Material& red = s.materials[1];
  EXPECT_EQ(red.name, "red");
  expectVec(red.ka, glm::vec3(0.2f), "red.ka");
  expectVec(red.kd, {0.8f, 0.1f, 0.1f}, "red.kd");
  expectVec(red.ks, glm::vec3(0.3f), "red.ks");
  EXPECT_FLOAT_EQ(red.shininess, 64.0f);
  expectVec(red.kr, glm::vec3(0.25f), "red.kr");
  expectVec(red.kt, {0, 0.1f, 0.2f}, "red.kt");
  EXPECT_FLOAT_EQ(red.ior, 1.33f);
  ASSERT_GE(red.diffuseTexture, 0);
  ASSERT_LT(std::size_t(red.diffuseTexture), s.textures.size());
  EXPECT_EQ(s.textures[red.diffuseTexture].width, 2);
  EXPECT_EQ(s.textures[red.diffuseTexture].height, 2);

  // sphere, box, plane, quad.obj (2 meshes: one per material), quad.obj with "red" (2 meshes).
  ASSERT_EQ(s.meshes.size(), 7u);
  EXPECT_EQ(s.meshes[0].name, "ball");
  EXPECT_EQ(s.meshes[0].material, 1);
  EXPECT_EQ(s.meshes[1].material, 0);
  EXPECT_EQ(s.meshes[3].material, 2);
  EXPECT_EQ(s.meshes[4].material, 3);
  EXPECT_EQ(s.meshes[5].material, 1);
  EXPECT_EQ(s.meshes[6].material, 1);
  EXPECT_EQ(s.source, dataDir() / "scene_full.json");
}

TEST(LoaderJson, TransformsAreAppliedToPositionsAndNormals) {
  const Scene s = loadScene(dataDir() / "scene_full.json");
  // Sphere of radius 0.5 translated up by 0.5: it rests on y = 0.
  auto [lo, hi] = bounds(s.meshes[0]);
  expectVec(lo, {-0.5f, 0.0f, -0.5f}, "sphere lo");
  expectVec(hi, {0.5f, 1.0f, 0.5f}, "sphere hi");
  // Box 1x2x3, scaled by 2, turned 90° about Y (x and z swap), moved to x = 5.
  std::tie(lo, hi) = bounds(s.meshes[1]);
  expectVec(lo, {5 - 3, -2, -1}, "box lo");
  expectVec(hi, {5 + 3, 2, 1}, "box hi");
  for (std::size_t i = 0; i < s.meshes[1].positions.size(); ++i) {
    // A box normal points from the centre towards its face: check it after the transform.
    const glm::vec3 n = s.meshes[1].normals[i];
    const glm::vec3 d = s.meshes[1].positions[i] - glm::vec3(5, 0, 0);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f) << "box normal " << i;
    EXPECT_GT(glm::dot(n, d), 0.0f) << "box normal " << i << " points inwards";
  }
  // The row-major matrix moved quad.obj down by 1.
  std::tie(lo, hi) = bounds(s.meshes[3]);
  expectVec(lo, {0, -1, 0}, "quad lo");
  expectVec(hi, {1, 0, 0}, "quad hi");
}

struct BadScene {
  const char* name;
  const char* json;
  std::vector<std::string> fragments;
};

void PrintTo(const BadScene& b, std::ostream* os) {
  *os << b.name << ": " << b.json;
}

class LoaderJsonRejects : public ::testing::TestWithParam<BadScene> {};

TEST_P(LoaderJsonRejects, WithMessageNamingFileAndKey) {
  ScratchDir dir;
  const auto file = dir.write("scene.json", GetParam().json);
  SCOPED_TRACE(std::string("input: ") + GetParam().json);
  expectInputError(file, GetParam().fragments);
}

#define CAM R"("camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov_y": 45})"
#define OBJ R"("objects": [{"shape": "sphere"}])"
INSTANTIATE_TEST_SUITE_P(
    BadInput, LoaderJsonRejects,
    ::testing::Values(
        BadScene{"malformed", "{\n  \"camera\": {,\n}", {"malformed JSON", "line 2"}},
        BadScene{
            "unknownTopKey", "{" CAM ", " OBJ R"(, "ambiant": 0.1})", {"unknown key \"ambiant\""}},
        BadScene{
            "unknownCameraKey",
            R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 45, "fovy": 3}, )" OBJ
            "}",
            {"camera", "unknown key \"fovy\""}},
        BadScene{"wrongType",
                 "{" CAM ", " OBJ R"(, "ambient": "dark"})",
                 {"ambient", "expected a number"}},
        BadScene{
            "wrongTypeWidth",
            R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 45, "width": 1.5}, )" OBJ
            "}",
            {"camera.width", "expected an integer"}},
        BadScene{"unknownMaterial",
                 "{" CAM
                 R"(, "objects": [{"shape": "box"}, {"shape": "box", "material": "gold"}]})",
                 {"objects[1].material", "unknown material \"gold\""}},
        BadScene{"fovZero",
                 R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 0}, )" OBJ "}",
                 {"camera.fov_y", "(0, 180)"}},
        BadScene{"fov180",
                 R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 180}, )" OBJ "}",
                 {"camera.fov_y"}},
        BadScene{
            "widthZero",
            R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 45, "width": 0}, )" OBJ
            "}",
            {"camera.width", "[1, 65536]"}},
        BadScene{
            "heightHuge",
            R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 45, "height": 70000}, )" OBJ
            "}",
            {"camera.height"}},
        BadScene{"missingObjects", "{" CAM "}", {"missing required key \"objects\""}},
        BadScene{"missingFov",
                 R"({"camera": {"position": [0,0,5], "look_at": [0,0,0]}, )" OBJ "}",
                 {"camera", "\"fov_y\""}},
        BadScene{"infiniteNumber",
                 "{" CAM ", " OBJ R"(, "ambient": 1e999})",
                 {"number overflow", "1e999"}},
        BadScene{"floatOverflow",
                 "{" CAM ", " OBJ R"(, "background": [1e300, 0, 0]})",
                 {"background[0]", "not finite"}},
        BadScene{"negativeShininess",
                 "{" CAM ", " OBJ R"(, "materials": {"m": {"shininess": -1}}})",
                 {"materials.m.shininess", "negative"}},
        BadScene{"iorZero",
                 "{" CAM ", " OBJ R"(, "materials": {"m": {"ior": 0}}})",
                 {"materials.m.ior", "positive"}},
        BadScene{"krAboveOne",
                 "{" CAM ", " OBJ R"(, "materials": {"m": {"kr": 1.5}}})",
                 {"materials.m.kr"}},
        BadScene{"unknownShape",
                 "{" CAM R"(, "objects": [{"shape": "torus"}]})",
                 {"objects[0].shape", "torus"}},
        BadScene{"shapeKeyOnWrongShape",
                 "{" CAM R"(, "objects": [{"shape": "box", "radius": 1}]})",
                 {"objects[0]", "unknown key \"radius\""}},
        BadScene{"meshAndShape",
                 "{" CAM R"(, "objects": [{"shape": "box", "mesh": "a.obj"}]})",
                 {"objects[0]", "exactly one"}},
        BadScene{"missingMeshFile",
                 "{" CAM R"(, "objects": [{"mesh": "nothere.obj"}]})",
                 {"objects[0].mesh", "nothere.obj"}},
        BadScene{"zeroRadius",
                 "{" CAM R"(, "objects": [{"shape": "sphere", "radius": 0}]})",
                 {"objects[0].radius"}},
        BadScene{
            "singularMatrix",
            "{" CAM
            R"(, "objects": [{"shape": "box", "transform": {"matrix": [[1,0,0,0],[0,0,0,0],[0,0,1,0],[0,0,0,1]]}}]})",
            {"objects[0].transform", "singular"}},
        BadScene{
            "matrixWithTranslate",
            "{" CAM
            R"(, "objects": [{"shape": "box", "transform": {"translate": [1,0,0], "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}}]})",
            {"objects[0].transform", "cannot be combined"}},
        BadScene{"unknownLightType",
                 "{" CAM ", " OBJ
                 R"(, "lights": [{"type": "area", "position": [0,0,0], "intensity": 1}]})",
                 {"lights[0].type", "area"}},
        BadScene{"directionalWithoutDirection",
                 "{" CAM ", " OBJ R"(, "lights": [{"type": "directional", "intensity": 1}]})",
                 {"lights[0]", "\"direction\""}},
        BadScene{"negativeIntensity",
                 "{" CAM ", " OBJ
                 R"(, "lights": [{"type": "point", "position": [0,0,0], "intensity": -1}]})",
                 {"lights[0].intensity"}},
        BadScene{"renderSppZero",
                 "{" CAM ", " OBJ R"(, "render": {"spp": 0}})",
                 {"render.spp", "[1, 65536]"}},
        BadScene{"renderUnknownPattern",
                 "{" CAM ", " OBJ R"(, "render": {"aa": "supersample"}})",
                 {"render.aa", "supersample"}},
        BadScene{"renderDepthTooDeep",
                 "{" CAM ", " OBJ R"(, "render": {"max_depth": 65}})",
                 {"render.max_depth", "[0, 64]"}},
        BadScene{"renderThresholdNegative",
                 "{" CAM ", " OBJ R"(, "render": {"aa_threshold": -0.5}})",
                 {"render.aa_threshold", "[0, 1]"}},
        BadScene{"renderUnknownKey",
                 "{" CAM ", " OBJ R"(, "render": {"samples": 4}})",
                 {"render", "unknown key \"samples\""}},
        BadScene{
            "upParallel",
            R"({"camera": {"position": [0,5,0], "look_at": [0,0,0], "up": [0,1,0], "fov_y": 45}, )" OBJ
            "}",
            {"camera.up", "parallel"}}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });
#undef CAM
#undef OBJ

TEST(LoaderJson, RenderHintsAreReadAsWrittenAndAbsentOnesStayUnset) {
  ScratchDir dir;
  const Scene hinted = loadScene(
      dir.write("hinted.json", R"({"render": {"spp": 16, "aa": "adaptive", "aa_threshold": 0.1,
                         "max_depth": 3}, "objects": [{"shape": "sphere"}]})"));
  EXPECT_EQ(hinted.render.spp, 16);
  EXPECT_EQ(hinted.render.aa, "adaptive");
  EXPECT_EQ(hinted.render.aaThreshold, 0.1f);
  EXPECT_EQ(hinted.render.maxDepth, 3);
  const Scene plain = loadScene(dir.write("plain.json", R"({"objects": [{"shape": "sphere"}]})"));
  EXPECT_FALSE(plain.render.spp || plain.render.aa || plain.render.aaThreshold ||
               plain.render.maxDepth);
}

TEST(LoaderJson, SceneWithoutCameraIsFramed) {
  ScratchDir dir;
  const Scene s = loadScene(dir.write(
      "scene.json", R"({"objects": [{"shape": "box", "transform": {"translate": [10, 0, 0]}}]})"));
  EXPECT_NEAR(s.camera.lookAt.x, 10.0f, 1e-5f) << "looks at the box's centre";
  EXPECT_GT(glm::length(s.camera.position - s.camera.lookAt), 0.87f) << "outside the box";
}

TEST(LoaderJson, MissingFileIsAnInputErrorNamingIt) {
  ScratchDir dir;
  expectInputError(dir.path() / "absent.json", {"not found"});
}

TEST(LoaderJson, UnknownExtensionIsAnInputError) {
  ScratchDir dir;
  expectInputError(dir.write("scene.txt", "{}"), {"unsupported", ".txt"});
}

TEST(LoaderJson, RelativeMeshPathsAreRelativeToTheSceneFolder) {
  ScratchDir dir;
  dir.write("sub/meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto file = dir.write("sub/scene.json",
                              R"({"camera": {"position": [0,0,5], "look_at": [0,0,0], "fov_y": 45},
          "objects": [{"mesh": "meshes/tri.obj"}]})");
  const Scene s = loadScene(file);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.triangleCount(), 1u);
  EXPECT_EQ(s.loadStats.normalsComputed, 1u);
}

TEST(LoaderJson, TheDocumentedExampleLoads) {
  const auto doc = dataDir() / ".." / ".." / ".." / "docs" / "scene-format.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t begin = text.find("```json\n"), end = text.find("```\n", begin + 8);
  ASSERT_NE(begin, std::string::npos) << "no ```json block in " << doc;
  std::string json = text.substr(begin + 8, end - begin - 8);
  // Stand-ins for the files the example names: a tiny texture and a one-triangle mesh.
  const std::size_t png = json.find("tiles.png");
  ASSERT_NE(png, std::string::npos);
  json.replace(png, 9, "tiles.ppm");
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "textures");
  std::filesystem::copy_file(dataDir() / "checker.ppm", dir.path() / "textures" / "tiles.ppm");
  dir.write("meshes/bunny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Scene s = loadScene(dir.write("example.json", json));
  EXPECT_EQ(s.meshes.size(), 4u) << json;
  EXPECT_EQ(s.lights.size(), 2u) << json;
  EXPECT_EQ(s.materials.size(), 4u) << json;
  EXPECT_EQ(s.textures.size(), 1u) << json;
}

TEST(LoaderJson, DefaultScenePathIsInTheScenesFolder) {
  EXPECT_EQ(defaultScenePath().filename(), "default.json");
  EXPECT_EQ(defaultScenePath().parent_path().filename(), "scenes");
}

}  // namespace
}  // namespace kdtrace
