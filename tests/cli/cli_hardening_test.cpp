// Absurd requests and hostile files end `kdtrace render` at once with exit code 2, a message that
// names the problem, and no output file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "cli/cli_runner.h"

namespace kdtrace::testing {
namespace {

struct Timed {
  CliResult result;
  double seconds = 0.0;
};

Timed runTimed(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  Timed t{runCli(args), 0.0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

std::string uniqueName(const std::string& name) {
  return name + "-" + std::to_string(getpid());
}

void expectRefusedAtOnce(const TempDir& dir, const std::string& args,
                         const std::filesystem::path& out, const std::string& mention) {
  const Timed t = runTimed(args + " -o " + out.string());
  EXPECT_EQ(t.result.exitCode, 2) << "kdtrace " << args << "\n" << t.result.output;
  EXPECT_NE(t.result.output.find(mention), std::string::npos)
      << "expected '" << mention << "' in the message of: kdtrace " << args << "\n"
      << t.result.output;
  EXPECT_LT(t.seconds, 5.0) << "refusing took " << t.seconds << " s: kdtrace " << args;
  EXPECT_EQ(dir.fileCount(), 0u) << "files left by: kdtrace " << args;
}

TEST(CliHardening, ImageTooLargeForMemoryIsRefusedBeforeRendering) {
  TempDir dir(uniqueName("huge"));
  expectRefusedAtOnce(dir, "render --width 60000 --height 60000", dir.path() / "out.png",
                      "60000x60000");
}

TEST(CliHardening, ImageWithAovsTooLargeForMemoryIsRefusedBeforeRendering) {
  TempDir dir(uniqueName("huge-aovs"));
  expectRefusedAtOnce(dir, "render --width 30000 --height 30000 --aovs", dir.path() / "out.exr",
                      "30000x30000");
}

TEST(CliHardening, GltfBufferClimbingOutOfItsFolderIsExitTwo) {
  TempDir dir(uniqueName("gltf-escape"));
  TempDir scenes(uniqueName("gltf-escape-scene"));
  const auto scene = scenes.write("climb.gltf", R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 16, "uri": "../../etc/hostname"}],
    "bufferViews": [{"buffer": 0, "byteLength": 16}]})");
  expectRefusedAtOnce(dir, "render " + scene.string(), dir.path() / "out.png", "escapes");
}

TEST(CliHardening, ObjMaterialLibraryOutsideItsFolderIsExitTwo) {
  TempDir dir(uniqueName("obj-escape"));
  TempDir scenes(uniqueName("obj-escape-scene"));
  const auto obj = scenes.write(
      "climb.obj", "mtllib ../../../../../../etc/hostname\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expectRefusedAtOnce(dir, "render " + obj.string(), dir.path() / "out.png", "escapes");
}

}  // namespace
}  // namespace kdtrace::testing
