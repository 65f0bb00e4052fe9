// Work units of a split render: `render --tile I/N` and `--crop` write EXR parts, and `merge`
// assembles them into exactly the image a single render makes (docs/cluster.md).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_runner.h"
#include "kdtrace/image_io.h"

namespace kdtrace::testing {
namespace {

// Jittered samples and the default scene's mirrors and glass: a pixel's value depends on its
// (seed, pixel, sample index) random numbers, which a crop must reproduce exactly.
const std::string kSize = " --width 96 --height 96 --spp 2 --seed 7 --threads 2";

CliResult render(const std::string& extra, const std::filesystem::path& out) {
  return runCli("render" + kSize + " " + extra + " -o " + out.string());
}

/// Same size and the same float bits in every pixel (and AOV, when present).
void expectIdentical(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.rgb.size(), b.rgb.size()) << what;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.rgb[i], &b.rgb[i], sizeof(glm::vec3)), 0)
        << what << ": pixel " << i % a.width << "," << i / a.width << " differs";
  ASSERT_EQ(a.depth.size(), b.depth.size()) << what;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    ASSERT_EQ(std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)), 0) << what << " depth " << i;
    ASSERT_EQ(a.primId[i], b.primId[i]) << what << " id " << i;
    ASSERT_EQ(a.instanceId[i], b.instanceId[i]) << what << " instance " << i;
  }
}

TEST(CliTiles, TilePartsMergeToTheSingleRenderInPngAndExr) {
  TempDir dir("tiles-merge");
  const auto& d = dir.path();
  ASSERT_EQ(render("", d / "single.png").exitCode, 0);
  ASSERT_EQ(render("", d / "single.exr").exitCode, 0);
  std::string parts;
  for (int i = 0; i < 3; ++i) {
    const auto part = d / ("part" + std::to_string(i) + ".exr");
    const CliResult r = render("--tile " + std::to_string(i) + "/3", part);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // 96 rows are 3 rows of 32-pixel tiles: part i is tile row i, the full width.
    const ImagePart p = readImagePart(part);
    EXPECT_EQ(p.fullWidth, 96);
    EXPECT_EQ(p.fullHeight, 96);
    EXPECT_EQ(p.window.x0, 0);
    EXPECT_EQ(p.window.x1, 96);
    EXPECT_EQ(p.window.y0, 32 * i) << "part " << i;
    EXPECT_EQ(p.window.y1, 32 * i + 32) << "part " << i;
    parts = part.string() + " " + parts;  // merged in reverse: order must not matter
  }
  for (const std::string ext : {".png", ".exr"}) {
    const auto merged = d / ("merged" + ext);
    const CliResult r = runCli("merge " + parts + "-o " + merged.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectIdentical(readImage(d / ("single" + ext)), readImage(merged), "merged " + ext);
  }
}

TEST(CliTiles, CropPartsWithAovsMergeToTheSingleRender) {
  TempDir dir("tiles-crop");
  const auto& d = dir.path();
  ASSERT_EQ(render("--aovs", d / "single.exr").exitCode, 0);
  // Crops that cut through tiles: the tile grid stays aligned to the whole image.
  const std::vector<std::string> crops{"0,0,50,40", "50,0,96,40", "0,40,96,96"};
  std::string parts;
  for (std::size_t i = 0; i < crops.size(); ++i) {
    const auto part = d / ("crop" + std::to_string(i) + ".exr");
    const CliResult r = render("--aovs --crop " + crops[i], part);
    ASSERT_EQ(r.exitCode, 0) << crops[i] << ": " << r.output;
    parts += part.string() + " ";
  }
  const ImagePart first = readImagePart(d / "crop0.exr");
  EXPECT_EQ(first.pixels.width, 50);
  EXPECT_EQ(first.pixels.height, 40);
  EXPECT_EQ(first.pixels.depth.size(), 50u * 40u) << "the part lost its AOVs";
  const CliResult r = runCli("merge " + parts + "-o " + (d / "merged.exr").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectIdentical(readImage(d / "single.exr"), readImage(d / "merged.exr"), "merged crops");
}

TEST(CliTiles, PartsOfAnInstancedSceneMergeToTheSingleRender) {
  TempDir dir("tiles-instanced");
  const auto& d = dir.path();
  // Two-level tracing must not change what a part computes: a sphere placed five times, one of
  // them mirrored, over a plane, with the instance AOV.
  const auto scene = d / "instanced.json";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 3, 6], "look_at": [0, 0, 0], "fov_y": 45},
    "lights": [{"type": "point", "position": [2, 5, 3], "intensity": 0.9}],
    "materials": {"glass": {"kd": 0.1, "ks": 0.5, "kr": 0.1, "kt": 0.8, "ior": 1.5}},
    "objects": [
      {"shape": "plane", "size": 8},
      {"name": "ball", "shape": "sphere", "radius": 0.5, "material": "glass",
       "transform": {"translate": [0, 0.5, 0]}},
      {"instance_of": "ball", "transform": {"translate": [1.2, 0.5, 0], "scale": [-1, 1, 1]}},
      {"instance_of": "ball", "transform": {"translate": [-1.2, 0.5, 0], "scale": [1, 0.5, 2]}},
      {"instance_of": "ball", "transform": {"translate": [0, 0.5, -1.5]}},
      {"instance_of": "ball", "transform": {"translate": [0.6, 1.4, 0.4], "scale": 0.4}}]})";
  const std::string args = "render " + scene.string() + kSize + " --aovs ";
  ASSERT_EQ(runCli(args + "-o " + (d / "single.exr").string()).exitCode, 0);
  std::string parts;
  for (int i = 0; i < 3; ++i) {
    const auto part = d / ("part" + std::to_string(i) + ".exr");
    const CliResult r = runCli(args + "--tile " + std::to_string(i) + "/3 -o " + part.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    parts += part.string() + " ";
  }
  const CliResult r = runCli("merge " + parts + "-o " + (d / "merged.exr").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Image single = readImage(d / "single.exr");
  expectIdentical(single, readImage(d / "merged.exr"), "merged instanced parts");
  std::size_t instanced = 0;
  for (std::uint32_t id : single.instanceId) instanced += id != 0xFFFFFFFFu;
  EXPECT_GT(instanced, 500u) << "the spheres should cover part of the image";
}

TEST(CliTiles, MergeRefusesOverlapGapAndSizeMismatchNamingThePart) {
  TempDir dir("tiles-bad-merge");
  const auto& d = dir.path();
  ASSERT_EQ(render("--tile 0/3", d / "top.exr").exitCode, 0);
  ASSERT_EQ(render("--crop 0,20,96,96", d / "lower.exr").exitCode, 0);
  ASSERT_EQ(render("--crop 0,32,96,64", d / "middle.exr").exitCode, 0);
  ASSERT_EQ(
      runCli("render --width 90 --height 96 --tile 1/3 -o " + (d / "narrow.exr").string()).exitCode,
      0);
  const std::string out = " -o " + (d / "out.png").string();
  struct Case {
    std::string parts, expected;
  };
  const std::vector<Case> cases{
      {"top.exr lower.exr", "lower.exr: its pixels 0,20,96,96 overlap"},
      {"top.exr middle.exr", "gap: pixel 0,64"},
      {"top.exr narrow.exr", "narrow.exr: part of a 90x96 image"},
      {"top.exr absent.exr", "absent.exr"},
  };
  for (const Case& c : cases) {
    std::string args;
    for (const std::string& name :
         {c.parts.substr(0, c.parts.find(' ')), c.parts.substr(c.parts.find(' ') + 1)})
      args += (d / name).string() + " ";
    const CliResult r = runCli("merge " + args + out);
    EXPECT_EQ(r.exitCode, 2) << c.parts << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.parts << ": " << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(d / "out.png")) << "a refused merge wrote an image";
}

TEST(CliTiles, BadTileAndCropValuesExitTwoNamingTheOption) {
  TempDir dir("tiles-bad-args");
  const auto exr = dir.path() / "part.exr";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--tile 3/3", "--tile"},     {"--tile 0/9", "exceeds the 3 rows"},
      {"--tile 1", "--tile"},       {"--tile -1/3", "--tile"},
      {"--crop 1,2,3", "--crop"},   {"--crop 0,0,200,10", "inside the 96x96"},
      {"--crop 5,5,5,9", "--crop"}, {"--tile 0/3 --crop 0,0,8,8", "excludes"},
  };
  for (const auto& [args, expected] : cases) {
    const CliResult r = render(args, exr);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << ": " << r.output;
  }
  const CliResult png = render("--tile 0/3", dir.path() / "part.png");
  EXPECT_EQ(png.exitCode, 2) << png.output;
  EXPECT_NE(png.output.find(".exr"), std::string::npos) << png.output;
  EXPECT_EQ(dir.fileCount(), 0u) << "a refused part left a file";
}

}  // namespace
}  // namespace kdtrace::testing
