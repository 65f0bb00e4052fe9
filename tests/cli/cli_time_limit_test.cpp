// `kdtrace render --time-limit`: a bad limit is refused naming the option; a limit long enough for
// every sample gives the very image of a plain render; without --spp the render stops at the limit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli/cli_runner.h"

namespace kdtrace::testing {
namespace {

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CliTimeLimit, ZeroNegativeAndNanAreRefusedNamingTheOption) {
  TempDir dir("time-limit-bad");
  const std::filesystem::path out = dir.path() / "out.png";
  for (const char* limit : {"0", "-1", "-0.5", "nan", "inf"}) {
    const CliResult r = runCli("render --width 16 --height 12 --time-limit " + std::string(limit) +
                               " -o " + out.string());
    EXPECT_EQ(r.exitCode, 2) << "--time-limit " << limit << "\n" << r.output;
    EXPECT_NE(r.output.find("--time-limit"), std::string::npos) << "--time-limit " << limit << "\n"
                                                                << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "--time-limit " << limit;
  }
}

TEST(CliTimeLimit, AmpleLimitGivesTheImageOfAPlainRender) {
  TempDir dir("time-limit-same");
  const std::string common = "render --width 40 --height 30 --spp 6 --seed 3 --threads 2 ";
  for (const char* aa : {"jitter", "adaptive"}) {
    const std::filesystem::path plain = dir.path() / "plain.png", timed = dir.path() / "timed.png";
    const CliResult a = runCli(common + "--aa " + aa + " -o " + plain.string());
    const CliResult b = runCli(common + "--aa " + aa + " --time-limit 600 -o " + timed.string());
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_NE(b.output.find("samples:   6 per pixel"), std::string::npos) << b.output;
    // PNG rather than EXR: the EXR header holds the time of writing.
    EXPECT_TRUE(fileBytes(plain) == fileBytes(timed)) << "--aa " << aa;
  }
}

TEST(CliTimeLimit, WithoutSppItStopsAtTheLimitAndSaysHowManySamples) {
  TempDir dir("time-limit-open");
  const std::filesystem::path out = dir.path() / "out.png";
  const CliResult r = runCli("render --width 24 --height 16 --time-limit 0.5 -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  // "N per pixel of 65536" (" at most" between them with the default scene's adaptive sampling)
  EXPECT_NE(r.output.find(" of 65536, in "), std::string::npos) << r.output;
}

}  // namespace
}  // namespace kdtrace::testing
