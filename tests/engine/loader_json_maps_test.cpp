// JSON materials' normal_texture, normal_scale, ke and emissive_texture.
#include <gtest/gtest.h>

#include <cmath>

#include "kdtrace/image_io.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

std::string sceneWith(const std::string& material) {
  return R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov_y": 40},
    "materials": {"m": )" +
         material + R"(},
    "objects": [{"shape": "sphere", "radius": 1, "material": "m"}]})";
}

void writeImageFile(const ScratchDir& dir, const std::string& name) {
  Image img;
  img.width = img.height = 1;
  img.rgb = {{0.5f, 0.5f, 1.0f}};  // stored as sRGB bytes 188, 188, 255
  writeImage(dir.path() / name, img);
}

TEST(LoaderJsonMaps, NormalTextureIsDataAndEmissionIsRead) {
  ScratchDir dir;
  writeImageFile(dir, "n.png");
  writeImageFile(dir, "e.png");
  const auto file = dir.write("maps.json", sceneWith(R"({"normal_texture": "n.png",
      "normal_scale": 0.5, "ke": [0.1, 0.2, 0.3], "emissive_texture": "e.png"})"));
  const Scene s = loadScene(file);
  const Material& m = s.materials.at(1);
  ASSERT_GE(m.normalTexture, 0);
  ASSERT_GE(m.emissiveTexture, 0);
  EXPECT_NE(m.normalTexture, m.emissiveTexture);
  EXPECT_EQ(m.normalScale, 0.5f);
  EXPECT_EQ(m.ke, glm::vec3(0.1f, 0.2f, 0.3f));
  const Texture& n = s.textures.at(std::size_t(m.normalTexture));
  EXPECT_TRUE(n.linear);
  EXPECT_NEAR(n.texels[0].x, 188 / 255.0f, 1e-6f) << "the stored byte, not sRGB-decoded";
  EXPECT_NEAR(s.textures.at(std::size_t(m.emissiveTexture)).texels[0].x, 0.5f, 5e-3f);
  EXPECT_EQ(s.meshes.at(0).tangents.size(), s.meshes[0].positions.size()) << "computed at load";
}

TEST(LoaderJsonMaps, AnEmissiveTextureAloneDefaultsKeToOne) {
  ScratchDir dir;
  writeImageFile(dir, "e.png");
  const Scene s = loadScene(dir.write("e.json", sceneWith(R"({"emissive_texture": "e.png"})")));
  EXPECT_EQ(s.materials.at(1).ke, glm::vec3(1.0f));
  const Scene none = loadScene(dir.write("none.json", sceneWith("{}")));
  EXPECT_EQ(none.materials.at(1).ke, glm::vec3(0.0f));
  EXPECT_EQ(none.materials.at(1).normalTexture, -1);
  EXPECT_TRUE(none.meshes.at(0).tangents.empty()) << "no normal map, no tangents";
}

TEST(LoaderJsonMaps, BadMapsAreRefusedNamingTheFileAndKey) {
  ScratchDir dir;
  testing::expectInputError(
      dir.write("gone.json", sceneWith(R"({"normal_texture": "missing-normals.png"})")),
      {"materials.m.normal_texture", "missing-normals.png"});
  testing::expectInputError(dir.write("scale.json", sceneWith(R"({"normal_scale": 2})")),
                            {"materials.m.normal_scale", "needs a normal_texture"});
  testing::expectInputError(dir.write("ke.json", sceneWith(R"({"ke": -1})")), {"materials.m.ke"});
}

}  // namespace
}  // namespace kdtrace
