// Instanced scenes on the command line: `kdtrace info` counts instances and stored and drawn
// triangles; a bad instance_of or scatter reference exits 2 naming the file and the JSON path.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.h"

namespace kdtrace::testing {
namespace {

constexpr const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(CliInstances, InfoCountsInstancesAndStoredAndDrawnTriangles) {
  TempDir dir("instances-info");
  dir.write("tri.obj", kTriangleObj);
  const auto scene = dir.write("scene.json", R"({"objects": [
    {"mesh": "tri.obj"}, {"mesh": "tri.obj", "transform": {"translate": [2, 0, 0]}},
    {"instance_of": "tri.obj", "transform": {"translate": [4, 0, 0]}},
    {"name": "floor", "shape": "plane", "size": 10}]})");
  const CliResult r = runCli("info " + scene.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("instances:  3\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("triangles:  3 stored, 5 drawn\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(instanced)"), std::string::npos) << r.output;
}

TEST(CliInstances, BadReferencesExitTwoNamingTheJsonPath) {
  TempDir dir("instances-bad");
  const std::pair<const char*, const char*> cases[] = {
      {R"({"name": "a", "instance_of": "b"}, {"name": "b", "instance_of": "a"})",
       "objects[0].instance_of: is part of a cycle"},
      {R"({"shape": "box"}, {"instance_of": "ghost"})", "objects[1].instance_of"},
      {R"({"name": "p", "shape": "plane"}, {"name": "p", "shape": "box"}, {"instance_of": "p"})",
       "objects[2].instance_of"},
      {R"({"name": "p", "shape": "plane"}, {"scatter": {"of": "p", "on": "q", "count": 3}})",
       "objects[1].scatter.on"},
  };
  for (const auto& [objects, mention] : cases) {
    const auto scene = dir.write("bad.json", std::string(R"({"objects": [)") + objects + "]}");
    const std::string render =
        "render --width 8 --height 8 -o " + (dir.path() / "out.png").string();
    for (const std::string& command : {std::string("info "), render + " "}) {
      const CliResult r = runCli(command + scene.string());
      EXPECT_EQ(r.exitCode, 2) << command << objects << "\n" << r.output;
      EXPECT_NE(r.output.find(scene.string() + ": " + mention), std::string::npos)
          << objects << "\n"
          << r.output;
    }
  }
}

}  // namespace
}  // namespace kdtrace::testing
