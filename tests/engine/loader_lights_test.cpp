// JSON spot lights and the glass options (fresnel, transmissive_shadows): read as written, with
// glTF's defaults where a key is left out, and every bad value refused naming the file and key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::expectInputError;
using testing::ScratchDir;

const std::string kCamera =
    R"("camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov_y": 45}, )"
    R"("objects": [{"shape": "sphere", "material": "glass"}])";

std::string sceneWith(const std::string& lights, const std::string& materials = "{\"glass\": {}}",
                      const std::string& top = "") {
  return "{" + kCamera + ", \"lights\": " + lights + ", \"materials\": " + materials + top + "}";
}

TEST(LoaderLights, SpotLightReadsEveryFieldAsWritten) {
  ScratchDir dir;
  const Scene s = loadScene(dir.write(
      "s.json", sceneWith(R"([{"type": "spot", "position": [1, 2, 3], "direction": [0, -2, 0],
          "inner_angle": 10, "outer_angle": 30, "intensity": [4, 5, 6],
          "falloff": "inverse_square"}])")));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, Light::Type::Spot);
  EXPECT_EQ(l.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(l.direction, glm::vec3(0, -1, 0)) << "normalised at load";
  EXPECT_EQ(l.innerAngle, 10.0f);
  EXPECT_EQ(l.outerAngle, 30.0f);
  EXPECT_EQ(l.intensity, glm::vec3(4, 5, 6));
  EXPECT_TRUE(l.inverseSquare);
}

TEST(LoaderLights, SpotLightAnglesDefaultToGltfs) {
  ScratchDir dir;
  const Scene s = loadScene(dir.write(
      "s.json",
      sceneWith(
          R"([{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "intensity": 1}])")));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].innerAngle, 0.0f);
  EXPECT_EQ(s.lights[0].outerAngle, 45.0f);
  EXPECT_FALSE(s.lights[0].inverseSquare);
}

TEST(LoaderLights, BadSpotLightsAreRefusedNamingFileAndKey) {
  const std::string spot = R"({"type": "spot", "position": [0, 2, 0], "intensity": 1, )";
  const std::vector<std::pair<std::string, std::vector<std::string>>> bad = {
      {spot + R"("direction": [0, -1, 0], "inner_angle": 30, "outer_angle": 20})",
       {"lights[0].outer_angle", "less than inner_angle"}},
      {spot + R"("direction": [0, -1, 0], "outer_angle": 91})",
       {"lights[0].outer_angle", "[0, 90]"}},
      {spot + R"("direction": [0, -1, 0], "inner_angle": -1})",
       {"lights[0].inner_angle", "[0, 90]"}},
      {spot + R"("direction": [0, -1, 0], "inner_angle": 1e39})", {"lights[0].inner_angle"}},
      {spot + R"("direction": [0, -1, 0], "inner_angle": "wide"})",
       {"lights[0].inner_angle", "number"}},
      {spot + R"("direction": [0, 0, 0]})", {"lights[0].direction", "zero"}},
      {spot + R"("inner_angle": 5})", {"lights[0]", "\"direction\""}},
      {R"({"type": "point", "position": [0, 2, 0], "intensity": 1, "outer_angle": 20})",
       {"lights[0].outer_angle", "only spot lights"}},
      {spot + R"("direction": [0, -1, 0], "falloff": "cubic"})", {"lights[0].falloff"}},
  };
  ScratchDir dir;
  for (const auto& [light, fragments] : bad) {
    SCOPED_TRACE("input: " + light);
    expectInputError(dir.write("s.json", sceneWith("[" + light + "]")), fragments);
  }
}

TEST(LoaderLights, GlassOptionsDefaultOffAndReadAsWritten) {
  ScratchDir dir;
  const Scene s = loadScene(dir.write(
      "s.json",
      sceneWith("[]",
                R"({"glass": {"fresnel": true, "transmissive_shadows": true}, "plain": {}})")));
  ASSERT_EQ(s.materials.size(), 3u);
  for (const Material& m : s.materials) {
    EXPECT_EQ(m.fresnel, m.name == "glass") << m.name;
    EXPECT_EQ(m.transmissiveShadows, m.name == "glass") << m.name;
  }
}

TEST(LoaderLights, SceneWideTransmissiveShadowsIsEachMaterialsDefault) {
  ScratchDir dir;
  const Scene s = loadScene(dir.write(
      "s.json", sceneWith("[]", R"({"glass": {}, "opaque": {"transmissive_shadows": false}})",
                          R"(, "transmissive_shadows": true)")));
  ASSERT_EQ(s.materials.size(), 3u);
  for (const Material& m : s.materials)
    EXPECT_EQ(m.transmissiveShadows, m.name != "opaque") << m.name;
}

TEST(LoaderLights, NonBooleanGlassOptionsAreRefused) {
  ScratchDir dir;
  expectInputError(dir.write("s.json", sceneWith("[]", R"({"glass": {"fresnel": 1}})")),
                   {"materials.glass.fresnel", "true or false"});
  expectInputError(dir.write("s.json", sceneWith("[]", "{}", R"(, "transmissive_shadows": "yes")")),
                   {"transmissive_shadows", "true or false"});
}

}  // namespace
}  // namespace kdtrace
