// Known texels through known UVs for each wrap mode on a non-power-of-two texture, and image
// files of other kinds (16-bit, grey, non-power-of-two) decoded from sRGB to linear.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "kdtrace/image_io.h"
#include "kdtrace/scene_loader.h"
#include "loader_test_util.h"
#include "scene/procedural_texture.h"
#include "shading/texture_sampling.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

float srgbDecode(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

/// 3 x 2 texels, texel (x, y) = (x, y, 10): every texel tells where it came from.
Texture threeByTwo(Texture::Wrap s, Texture::Wrap t) {
  Texture tex;
  tex.width = 3;
  tex.height = 2;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) tex.texels.push_back({float(x), float(y), 10.0f});
  tex.wrapS = s;
  tex.wrapT = t;
  return tex;
}

/// The uv of the centre of texel (x, y) of a w x h texture, shifted by whole texels (kx, ky).
glm::vec2 centre(int x, int y, int w, int h) {
  return {(float(x) + 0.5f) / float(w), 1.0f - (float(y) + 0.5f) / float(h)};
}

void expectTexel(const Texture& t, glm::vec2 uv, glm::vec2 texel, const char* what) {
  const glm::vec3 c = sampleBilinear(t, uv);
  EXPECT_NEAR(c.x, texel.x, 1e-4f) << what << " at uv (" << uv.x << ", " << uv.y << ")";
  EXPECT_NEAR(c.y, texel.y, 1e-4f) << what << " at uv (" << uv.x << ", " << uv.y << ")";
}

TEST(TextureSampling, EachWrapModeFindsTheKnownTexelOutsideTheUnitSquare) {
  using W = Texture::Wrap;
  // u = centre of texel column -1 (one texel left of the image) and column 4 (one past the end).
  const float uLeft = -0.5f / 3.0f, uRight = 4.5f / 3.0f;
  const float vRow = centre(0, 1, 3, 2).y;  // row 1
  const Texture repeat = threeByTwo(W::Repeat, W::Repeat);
  expectTexel(repeat, {uLeft, vRow}, {2, 1}, "repeat: column -1 is column 2");
  expectTexel(repeat, {uRight, vRow}, {1, 1}, "repeat: column 4 is column 1");
  expectTexel(repeat, centre(1, 0, 3, 2) + glm::vec2(-2.0f, 3.0f), {1, 0}, "repeat: whole periods");
  const Texture clamp = threeByTwo(W::ClampToEdge, W::ClampToEdge);
  expectTexel(clamp, {uLeft, vRow}, {0, 1}, "clamp: column -1 is column 0");
  expectTexel(clamp, {uRight, vRow}, {2, 1}, "clamp: column 4 is column 2");
  expectTexel(clamp, {0.5f, 7.0f}, {1, 0}, "clamp: far above is row 0");
  const Texture mirror = threeByTwo(W::MirroredRepeat, W::MirroredRepeat);
  expectTexel(mirror, {uLeft, vRow}, {0, 1}, "mirror: column -1 is column 0");
  expectTexel(mirror, {uRight, vRow}, {1, 1}, "mirror: column 4 is column 1 (3 2 1 0 | 0 1 2)");
  expectTexel(mirror, {(6.5f) / 3.0f, vRow}, {0, 1}, "mirror: column 6 is column 0 again");
  // Mixed: S repeats, T clamps.
  const Texture mixed = threeByTwo(W::Repeat, W::ClampToEdge);
  expectTexel(mixed, {uLeft, -3.0f}, {2, 1}, "repeat S, clamp T");
}

TEST(TextureSampling, BilinearWeightsBetweenTexelCentres) {
  const Texture t = threeByTwo(Texture::Wrap::ClampToEdge, Texture::Wrap::ClampToEdge);
  // A quarter of the way from texel (0, 0) to (1, 0), halfway from row 0 to row 1.
  const glm::vec2 uv = {(0.5f + 0.25f) / 3.0f, 0.5f};
  expectTexel(t, uv, {0.25f, 0.5f}, "bilinear");
}

TEST(TextureImages, SixteenBitGreyNonPowerOfTwoDecodesFromSrgb) {
  const auto file = std::filesystem::path(KDTRACE_TEST_DATA_DIR) / "scenes/height-3x2-gray16.png";
  const Texture t = readTexture(file);
  ASSERT_EQ(t.width, 3);
  ASSERT_EQ(t.height, 2);
  const float stored[] = {0.0f, 32768.0f / 65535, 1.0f, 1.0f, 16384.0f / 65535, 0.0f};
  for (int i = 0; i < 6; ++i) {
    const glm::vec3 c = t.texels[std::size_t(i)];
    EXPECT_NEAR(c.r, srgbDecode(stored[i]), 1e-5f) << "texel " << i;
    EXPECT_EQ(c.r, c.g) << "grey spreads to RGB, texel " << i;
    EXPECT_EQ(c.r, c.b) << "texel " << i;
  }
}

TEST(TextureImages, EightBitGreyOddSizedPgmDecodesFromSrgb) {
  ScratchDir dir;
  const auto file = dir.path() / "grey.pgm";
  {
    std::ofstream out(file, std::ios::binary);
    out << "P5\n5 3\n255\n";
    for (int i = 0; i < 15; ++i) out.put(char(i * 17));
  }
  const Texture t = readTexture(file);
  ASSERT_EQ(t.width, 5);
  ASSERT_EQ(t.height, 3);
  for (int i = 0; i < 15; ++i)
    EXPECT_NEAR(t.texels[std::size_t(i)].g, srgbDecode(float(i * 17) / 255.0f), 1e-5f) << i;
}

TEST(TextureImages, CheckerMaterialTextureHasItsColours) {
  const Texture t = makeCheckerTexture(4, 16, glm::vec3(1, 0, 0), glm::vec3(0, 0, 1));
  ASSERT_EQ(t.width, 64);
  expectTexel(t, centre(8, 8, 64, 64), {1, 0}, "top-left square is colour a");
  expectTexel(t, centre(24, 8, 64, 64), {0, 0}, "the next square is colour b");
  expectTexel(t, centre(24, 24, 64, 64), {1, 0}, "diagonal neighbour is colour a");
  ScratchDir dir;
  const auto file = dir.write("c.json", R"({"materials": {"m": {"diffuse_texture":
      {"checker": {"squares": 4, "colours": [[1, 0, 0], [0, 0, 1]]}}}},
      "objects": [{"shape": "sphere", "material": "m"}, {"shape": "box", "material": "m"}]})");
  const Scene s = loadScene(file);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].texels, t.texels);
  EXPECT_EQ(s.materials.at(1).diffuseTexture, 0);
  const auto bad = dir.write("b.json", R"({"materials": {"m": {"diffuse_texture":
      {"checker": {"squares": 0}}}}, "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(bad, {"materials.m.diffuse_texture.checker.squares"});
  const auto missing = dir.write("m.json", R"({"materials": {"m": {"diffuse_texture":
      "nothere.png"}}, "objects": [{"shape": "sphere"}]})");
  testing::expectInputError(missing, {"materials.m.diffuse_texture", "nothere.png"});
}

}  // namespace
}  // namespace kdtrace
