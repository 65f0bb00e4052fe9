// The sky: rays that leave the scene see the right cube face's texel, the right equirectangular
// texel, or the procedural gradient and sun; missing faces are InputErrors naming the file.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "kdtrace/image_io.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"
#include "render/whitted.h"
#include "render_test_scene.h"
#include "shading/sky.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

constexpr std::array<const char*, 6> kFaces{"px", "nx", "py", "ny", "pz", "nz"};

/// A 2x2 face image whose texels differ from each other and from every other face's.
Image faceImage(int face) {
  Image img;
  img.width = img.height = 2;
  for (int t = 0; t < 4; ++t)
    img.rgb.push_back({float(face + 1) / 7.0f, float(t + 1) / 5.0f, 0.3f});
  return img;
}

/// A scene of six tiny face images and a cube sky, plus one small triangle off to the side (the
/// accelerator needs something to hold), loaded through the JSON reader.
Scene cubeSkyScene(const ScratchDir& dir) {
  std::string faces;
  for (int f = 0; f < 6; ++f) {
    writeImage(dir.path() / (std::string(kFaces[std::size_t(f)]) + ".png"), faceImage(f));
    faces += std::string(f ? ", " : "") + "\"" + kFaces[std::size_t(f)] + "\": \"" +
             kFaces[std::size_t(f)] + ".png\"";
  }
  const auto file = dir.write("sky.json", R"({"sky": {"type": "cube", "faces": {)" + faces +
                                              R"(}}, "objects": [{"shape": "sphere", "radius": 0.01,
                                              "transform": {"translate": [0.3, 0.2, 0.1]}}]})");
  return loadScene(file);
}

/// The direction through the centre of texel (col, row) of a 2x2 face, written out from the
/// OpenGL specification's table 8.19 (row 0 at t = 0) rather than from the code under test.
glm::vec3 texelDirection(int face, int col, int row) {
  const float sc = float(col) - 0.5f, tc = float(row) - 0.5f;  // 2s - 1, 2t - 1
  switch (face) {
    case 0:
      return {1, -tc, -sc};
    case 1:
      return {-1, -tc, sc};
    case 2:
      return {sc, 1, tc};
    case 3:
      return {sc, -1, -tc};
    case 4:
      return {sc, -tc, 1};
    default:
      return {-sc, -tc, -1};
  }
}

class CubeSky : public ::testing::TestWithParam<int> {};

TEST_P(CubeSky, RayLeavingTheSceneSeesItsFaceTexel) {
  const int face = GetParam();
  ScratchDir dir;
  const Scene scene = cubeSkyScene(dir);
  ASSERT_EQ(scene.sky.type, Sky::Type::Cube);
  const SceneGeometry geometry(scene);
  const WhittedIntegrator integrator(scene, geometry, 2);
  const Texture expected =
      readTexture(dir.path() / (std::string(kFaces[std::size_t(face)]) + ".png"));
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 2; ++col) {
      const glm::vec3 d = glm::normalize(texelDirection(face, col, row));
      RayCounts counts;
      // From the world origin, in the geometry's scene-local coordinates.
      const glm::vec3 o = geometry.toLocal(glm::vec3(0.0f));
      const glm::vec3 c = integrator.trace({{o.x, o.y, o.z}, {d.x, d.y, d.z}}, 0, counts);
      const glm::vec3 want = expected.texels[std::size_t(row * 2 + col)];
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(c[k], want[k], 1e-5f)
            << "face " << kFaces[std::size_t(face)] << " texel (col " << col << ", row " << row
            << ") direction (" << d.x << ", " << d.y << ", " << d.z << ") channel " << k;
    }
}

INSTANTIATE_TEST_SUITE_P(EachFace, CubeSky, ::testing::Range(0, 6), [](const auto& info) {
  return std::string(kFaces[std::size_t(info.param)]);
});

/// Writes the six face images; returns the JSON "faces" members naming them.
std::string writeFaces(const ScratchDir& dir) {
  std::string faces;
  for (int f = 0; f < 6; ++f) {
    writeImage(dir.path() / (std::string(kFaces[std::size_t(f)]) + ".png"), faceImage(f));
    faces += std::string(f ? ", " : "") + "\"" + kFaces[std::size_t(f)] + "\": \"" +
             kFaces[std::size_t(f)] + ".png\"";
  }
  return faces;
}

std::filesystem::path cubeSkyFile(const ScratchDir& dir, const std::string& extra) {
  return dir.write("sky.json", R"({"sky": {"type": "cube", )" + extra + R"(, "faces": {)" +
                                   writeFaces(dir) + R"(}}, "objects": [{"shape": "sphere"}]})");
}

Scene cubeSkySceneWith(const ScratchDir& dir, const std::string& extra) {
  return loadScene(cubeSkyFile(dir, extra));
}

TEST(Sky, LeftHandedFacesPutPlusZAhead) {
  ScratchDir dir;
  const Scene s = cubeSkySceneWith(dir, R"("left_handed": true)");
  ASSERT_TRUE(s.sky.leftHanded);
  // Looking down -Z, the lookup reads face +Z; its top-left texel is up and to the left (-X).
  const glm::vec3 d = glm::normalize(glm::vec3(-0.5f, 0.5f, -1.0f));
  const glm::vec3 c = skyRadiance(s.sky, glm::vec3(0), d);
  const glm::vec3 want = s.sky.images[4].texels[0];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], want[k], 1e-5f) << k;
}

TEST(Sky, RotatedFaceIsTurnedClockwise) {
  ScratchDir plainDir, turnedDir;
  const Scene plain = cubeSkySceneWith(plainDir, R"("left_handed": false)");
  const Scene turned = cubeSkySceneWith(turnedDir, R"("rotate": {"py": 90})");
  const auto& a = plain.sky.images[2].texels;
  const auto& b = turned.sky.images[2].texels;
  // 2x2 texels [0 1; 2 3] turned clockwise are [2 0; 3 1].
  EXPECT_EQ(b[0], a[2]);
  EXPECT_EQ(b[1], a[0]);
  EXPECT_EQ(b[2], a[3]);
  EXPECT_EQ(b[3], a[1]);
  EXPECT_EQ(turned.sky.images[0].texels, plain.sky.images[0].texels) << "other faces unchanged";
  ScratchDir badDir;
  testing::expectInputError(cubeSkyFile(badDir, R"("rotate": {"py": 45})"),
                            {"sky.rotate.py", "90"});
}

TEST(Sky, CubeFaceSelectsTheMajorAxis) {
  glm::vec2 st;
  EXPECT_EQ(cubeFace({0.9f, 0.5f, -0.5f}, st), 0);
  EXPECT_EQ(cubeFace({-0.9f, 0.5f, 0.5f}, st), 1);
  EXPECT_EQ(cubeFace({0.1f, 0.9f, 0.5f}, st), 2);
  EXPECT_EQ(cubeFace({0.1f, -0.9f, 0.5f}, st), 3);
  EXPECT_EQ(cubeFace({0.1f, 0.2f, 0.9f}, st), 4);
  EXPECT_EQ(cubeFace({0.1f, 0.2f, -0.9f}, st), 5);
  EXPECT_EQ(cubeFace({1.0f, 1.0f, 1.0f}, st), 0) << "ties go to X";
  EXPECT_EQ(cubeFace({0.0f, -1.0f, 1.0f}, st), 3) << "then to Y";
}

TEST(Sky, EquirectCentreIsMinusZAndTopRowIsUp) {
  Sky sky;
  sky.type = Sky::Type::Equirect;
  Texture t;
  t.width = 4;
  t.height = 2;
  for (int i = 0; i < 8; ++i) t.texels.push_back(glm::vec3(float(i)));
  t.wrapT = Texture::Wrap::ClampToEdge;
  sky.images.push_back(t);
  const auto uv = [](glm::vec3 d) { return equirectUv(glm::normalize(d)); };
  EXPECT_NEAR(uv({0, 0, -1}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(uv({1, 0, 0}).x, 0.75f, 1e-6f);
  EXPECT_NEAR(uv({-1, 0, 0}).x, 0.25f, 1e-6f);
  EXPECT_NEAR(uv({0, 1, 0}).y, 1.0f, 1e-6f);
  EXPECT_NEAR(uv({0, -1, 0}).y, 0.0f, 1e-6f);
  // Texel (col 2, row 0) has its centre at u = 0.625, v = 0.75: azimuth 45° towards +X from -Z,
  // elevation 45°.
  const glm::vec3 d = glm::normalize(glm::vec3(0.5f, std::sqrt(0.5f), -0.5f));
  EXPECT_NEAR(skyRadiance(sky, glm::vec3(0), d).x, 2.0f, 1e-4f) << "texel (2, 0)";
}

TEST(Sky, ProceduralGradientAndSunDisc) {
  Sky sky;
  sky.type = Sky::Type::Procedural;
  sky.zenith = {0, 0, 1};
  sky.horizon = {1, 1, 1};
  sky.ground = {0.2f, 0.1f, 0};
  sky.sunDirection = glm::normalize(glm::vec3(1, 1, 0));
  sky.sunColour = glm::vec3(10.0f);
  sky.sunAngularRadius = 2.0f;
  const glm::vec3 bg(0.5f);
  EXPECT_EQ(skyRadiance(sky, bg, {0, 1, 0}), sky.zenith);
  EXPECT_EQ(skyRadiance(sky, bg, {0, 0, -1}), sky.horizon);
  EXPECT_EQ(skyRadiance(sky, bg, {0, -1, 0}), sky.ground);
  const glm::vec3 sun = skyRadiance(sky, bg, sky.sunDirection);
  EXPECT_GT(sun.x, 10.0f) << "the sun disc adds its colour";
  const float off = glm::radians(3.0f);  // just outside the disc
  const glm::vec3 beside = {std::cos(glm::radians(45.0f) + off),
                            std::sin(glm::radians(45.0f) + off), 0};
  EXPECT_LT(skyRadiance(sky, bg, beside).x, 1.0f);
  sky.type = Sky::Type::None;
  EXPECT_EQ(skyRadiance(sky, bg, {0, 1, 0}), bg) << "no sky: the background";
}

TEST(Sky, MirrorReflectsTheSky) {
  Scene scene = test::emptyScene();
  scene.sky.type = Sky::Type::Procedural;
  scene.sky.zenith = {0.1f, 0.2f, 0.9f};
  scene.sky.sunColour = glm::vec3(0.0f);
  Material mirror = test::blackMaterial();
  mirror.kr = glm::vec3(1.0f);
  test::addHorizontalSquare(scene, 0.0f, 5.0f, test::addMaterial(scene, mirror));
  const SceneGeometry geometry(scene);
  const WhittedIntegrator integrator(scene, geometry, 1);
  RayCounts counts;
  const glm::vec3 c = integrator.trace({{0, 1, 0}, {0, -1, 0}}, 0, counts);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], scene.sky.zenith[k], 1e-6f) << k;
}

TEST(Sky, MissingFaceIsAnInputErrorNamingTheFile) {
  ScratchDir dir;
  for (int f = 0; f < 5; ++f)
    writeImage(dir.path() / (std::string(kFaces[std::size_t(f)]) + ".png"), faceImage(f));
  const auto file = dir.write("sky.json", R"({"sky": {"type": "cube", "faces": {"px": "px.png",
      "nx": "nx.png", "py": "py.png", "ny": "ny.png", "pz": "pz.png", "nz": "gone.png"}},
      "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(file, {"sky.faces.nz", "gone.png"});
  const auto eq = dir.write("eq.json", R"({"sky": {"type": "equirect", "image": "none.jpg"},
      "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(eq, {"sky.image", "none.jpg"});
}

TEST(Sky, BadSkyKeysAreRejected) {
  ScratchDir dir;
  const auto wrongType =
      dir.write("a.json", R"({"sky": {"type": "dome"}, "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(wrongType, {"sky.type", "dome"});
  const auto unknown = dir.write("b.json", R"({"sky": {"type": "procedural", "sun": 1},
      "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(unknown, {"sky", "unknown key \"sun\""});
  Image wide;
  wide.width = 2;
  wide.height = 1;
  wide.rgb.assign(2, glm::vec3(0.5f));
  writeImage(dir.path() / "wide.png", wide);
  const auto notSquare = dir.write("c.json", R"({"sky": {"type": "cube", "faces": {"px": "wide.png",
      "nx": "wide.png", "py": "wide.png", "ny": "wide.png", "pz": "wide.png", "nz": "wide.png"}},
      "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(notSquare, {"sky.faces.px", "square"});
}

}  // namespace
}  // namespace kdtrace
