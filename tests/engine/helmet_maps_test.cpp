// DamagedHelmet (the team's assets) rendered with its normal and emissive maps: the maps show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"

namespace kdtrace {
namespace {

// Compiled only where the assets were found (tests/CMakeLists.txt).
#if KDTRACE_HAVE_ASSETS
Image renderSmall(const Scene& scene) {
  const SceneGeometry geometry(scene);
  RenderSettings s;
  s.width = s.height = 128;
  s.threads = 2;
  return render(scene, geometry, s).image;
}

float maxChannel(glm::vec3 c) {
  return std::max({c.x, c.y, c.z});
}

TEST(HelmetMaps, EmissivePartsAreBrightAndTheNormalMapChangesTheShading) {
  const auto file = testing::assetsDir() / "gltf/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const Scene mapped = loadScene(file);
  const Material& m = mapped.materials.at(std::size_t(mapped.meshes.at(0).material));
  ASSERT_GE(m.emissiveTexture, 0);
  ASSERT_GE(m.normalTexture, 0);
  Scene dark = mapped, flat = mapped;
  for (Material& d : dark.materials) d.ke = glm::vec3(0.0f);
  for (Material& f : flat.materials) f.normalTexture = -1;
  const Image a = renderSmall(mapped), b = renderSmall(dark), c = renderSmall(flat);
  // Emissive pixels: where emission adds at least 0.1 in some channel. They must be a visible
  // part of the helmet (the visor's rim, the lamps and the panel lights) and stand out: brighter
  // on average than the rest of the helmet by a wide margin.
  std::size_t helmet = 0, emissive = 0, bent = 0;
  double emissiveLight = 0.0, otherLight = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    if (b.rgb[i] == dark.background) continue;
    ++helmet;
    bent += a.rgb[i] != c.rgb[i];
    if (maxChannel(a.rgb[i] - b.rgb[i]) >= 0.1f) {
      ++emissive;
      emissiveLight += maxChannel(a.rgb[i]);
    } else {
      otherLight += maxChannel(a.rgb[i]);
    }
  }
  ASSERT_GT(helmet, 1000u);
  const double emissiveMean = emissive ? emissiveLight / double(emissive) : 0.0;
  const double otherMean = otherLight / double(helmet - emissive);
  std::printf(
      "helmet %zu px: %zu emissive (mean max channel %.3f), the rest %.3f; %zu changed by "
      "the normal map\n",
      helmet, emissive, emissiveMean, otherMean, bent);
  EXPECT_GT(emissive, helmet / 100);
  EXPECT_LT(emissive, helmet / 4);
  EXPECT_GT(emissiveMean, 0.3);
  EXPECT_GT(emissiveMean, 2.0 * otherMean);
  EXPECT_GT(bent, helmet / 2) << "the normal map must change most of the helmet's shading";
}
#endif

}  // namespace
}  // namespace kdtrace
