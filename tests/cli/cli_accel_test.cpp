// `--accel embree` renders and is named in the summary and by `kdtrace info` where the build has
// Embree, and is refused with exit code 2 naming the option where it has not.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.h"
#include "kdtrace/accelerator.h"

namespace kdtrace::testing {
namespace {

TEST(CliAccel, EmbreeRendersAndIsNamedOrIsRefusedWithExitTwo) {
  TempDir dir("accel-embree");
  const std::string mesh = dir.write("tri.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n").string();
  const std::filesystem::path out = dir.path() / "out.png";
  const CliResult r =
      runCli("render " + mesh + " --accel embree --width 16 --height 12 -o " + out.string());
  const CliResult info = runCli("info " + mesh + " --accel embree");
  if (acceleratorAvailable(AcceleratorKind::Embree)) {
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("accel:     embree"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(out));
    EXPECT_EQ(info.exitCode, 0) << info.output;
    EXPECT_NE(info.output.find("accelerator: embree"), std::string::npos) << info.output;
  } else {
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("--accel"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(info.exitCode, 2) << info.output;
  }
}

}  // namespace
}  // namespace kdtrace::testing
