// Bad input reaches the user as a clear message naming the file or option, exit code 2, and no
// output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.h"

namespace kdtrace::testing {
namespace {

constexpr const char* kTriangleObj =
    "v -1 -1 0\nv 1 -1 0\nv 0 1 0\n"
    "f 1 2 3\n";

void expectRefused(const TempDir& dir, const std::string& args, const std::string& mention) {
  const std::filesystem::path out = dir.path() / "out.png";
  const std::size_t before = dir.fileCount();
  const CliResult r = runCli(args + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 2) << "kdtrace " << args << "\n" << r.output;
  EXPECT_NE(r.output.find(mention), std::string::npos)
      << "message should mention '" << mention << "' for: kdtrace " << args << "\n"
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "output written for: kdtrace " << args;
  EXPECT_EQ(dir.fileCount(), before) << "stray files left by: kdtrace " << args;
}

TEST(CliBadInput, MissingSceneFileIsNamed) {
  TempDir dir("missing");
  expectRefused(dir, "render " + (dir.path() / "nope.json").string(), "nope.json");
}

TEST(CliBadInput, MalformedJsonIsNamed) {
  TempDir dir("malformed");
  const auto scene = dir.write("broken.json", "{ \"camera\": { \"fov_y\": 45, ");
  expectRefused(dir, "render " + scene.string(), "broken.json");
}

TEST(CliBadInput, UnknownKeyIsNamed) {
  TempDir dir("unknown-key");
  const auto scene = dir.write("typo.json", "{ \"bogus_key\": 1 }");
  expectRefused(dir, "render " + scene.string(), "bogus_key");
}

TEST(CliBadInput, MissingNormalTextureIsNamed) {
  TempDir dir("normal-map");
  const auto scene =
      dir.write("bumpy.json", R"({"materials": {"m": {"normal_texture": "no-such-normals.png"}},
      "objects": [{"shape": "sphere", "material": "m"}]})");
  expectRefused(dir, "render " + scene.string(), "no-such-normals.png");
}

TEST(CliBadInput, NanVertexIsNamed) {
  TempDir dir("nan");
  const auto mesh = dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  expectRefused(dir, "render " + mesh.string(), "nan.obj");
}

TEST(CliBadInput, IndexOutOfRangeIsNamed) {
  TempDir dir("index");
  const auto mesh = dir.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  expectRefused(dir, "render " + mesh.string(), "range.obj");
}

TEST(CliBadInput, AbsurdOptionsAreNamed) {
  TempDir dir("options");
  const std::string mesh = dir.write("tri.obj", kTriangleObj).string();
  expectRefused(dir, "render " + mesh + " --spp 0", "spp");
  expectRefused(dir, "render " + mesh + " --depth -1", "depth");
  expectRefused(dir, "render " + mesh + " --width 0 --height 0", "width");
  expectRefused(dir, "render " + mesh + " --width 200000 --height 200000", "width");
  expectRefused(dir, "render " + mesh + " --threads -3", "threads");
  expectRefused(dir, "render " + mesh + " --aa sobolish", "aa");
  expectRefused(dir, "render " + mesh + " --min-weight -0.5", "--min-weight");
  expectRefused(dir, "render " + mesh + " --min-weight nan", "--min-weight");
  expectRefused(dir, "render " + mesh + " --min-weight 1.5", "--min-weight");
  expectRefused(dir, "render " + mesh + " --integrator breadth-first", "integrator");
}

TEST(CliBadInput, BadSpotConesAreNamed) {
  TempDir dir("spot");
  const std::string head = R"({"objects": [{"shape": "sphere"}], "lights": [{"type": "spot",
      "position": [0, 3, 0], "direction": [0, -1, 0], "intensity": 1, )";
  const std::pair<const char*, const char*> bad[] = {
      {R"("inner_angle": 40, "outer_angle": 30)", "outer_angle"},
      {R"("outer_angle": 120)", "outer_angle"},
      {R"("inner_angle": -5)", "inner_angle"},
      {R"("inner_angle": NaN)", "malformed JSON"}};
  for (const auto& [cone, mention] : bad) {
    const auto scene = dir.write("spot.json", head + cone + "}]}");
    expectRefused(dir, "render " + scene.string(), "spot.json");
    expectRefused(dir, "render " + scene.string(), mention);
  }
}

TEST(CliBadInput, UnknownOutputFormatIsNamed) {
  TempDir dir("format");
  const std::string mesh = dir.write("tri.obj", kTriangleObj).string();
  const CliResult r = runCli("render " + mesh + " -o " + (dir.path() / "out.bmpx").string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("out.bmpx"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.bmpx"));
}

}  // namespace
}  // namespace kdtrace::testing
