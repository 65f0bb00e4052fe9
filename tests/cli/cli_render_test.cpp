// The CLI renders, reports and traces ray files as documented.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "cli/cli_runner.h"

namespace kdtrace::testing {
namespace {

TEST(CliRender, DefaultSceneRendersWithoutArguments) {
  TempDir dir("default");
  const auto out = dir.path() / "default.png";
  const CliResult r = runCli("render --width 64 --height 48 -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_GT(std::filesystem::file_size(out), 100u);
  EXPECT_EQ(dir.fileCount(), 1u) << "temporary files left behind";
  EXPECT_NE(r.output.find("triangles"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Mrays/s"), std::string::npos) << r.output;
}

/// The "primary" count of the summary's rays line, or -1.
long long primaryRays(const std::string& output) {
  const std::size_t at = output.find("rays:");
  return at == std::string::npos ? -1 : std::stoll(output.substr(at + 5));
}

// docs/scene-format.md, "render": the scene's hints apply where the command line is silent.
TEST(CliRender, SceneRenderHintsApplyUnlessTheCommandLineSetsThem) {
  TempDir dir("hints");
  const auto scene = dir.write(
      "hinted.json",
      R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov_y": 40, "width": 16,
          "height": 8}, "render": {"spp": 3, "aa": "grid"},
          "objects": [{"shape": "sphere", "radius": 1}]})");
  const auto out = dir.path() / "hinted.png";
  const CliResult hinted = runCli("render " + scene.string() + " -o " + out.string());
  ASSERT_EQ(hinted.exitCode, 0) << hinted.output;
  EXPECT_EQ(primaryRays(hinted.output), 16 * 8 * 3) << hinted.output;
  const CliResult given = runCli("render " + scene.string() + " --spp 2 -o " + out.string());
  ASSERT_EQ(given.exitCode, 0) << given.output;
  EXPECT_EQ(primaryRays(given.output), 16 * 8 * 2) << given.output;
}

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CliRender, BothIntegratorsWriteTheSamePngAndAreNamedInTheSummary) {
  TempDir dir("integrators");
  std::string png[2];
  const char* const names[2] = {"wavefront", "recursive"};
  for (int i = 0; i < 2; ++i) {
    const auto out = dir.path() / (std::string(names[i]) + ".png");
    const CliResult r = runCli("render --width 64 --height 48 --spp 2 --integrator " +
                               std::string(names[i]) + " -o " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(std::string(names[i]) + " integrator"), std::string::npos) << r.output;
    png[i] = fileBytes(out);
  }
  EXPECT_FALSE(png[0].empty());
  EXPECT_TRUE(png[0] == png[1]) << "the wavefront and the recursive PNGs differ";
  const CliResult byDefault =
      runCli("render --width 8 --height 6 -o " + (dir.path() / "default.png").string());
  EXPECT_NE(byDefault.output.find("wavefront integrator"), std::string::npos) << byDefault.output;
}

TEST(CliRender, ExrWithAovsIsWritten) {
  TempDir dir("exr");
  const auto out = dir.path() / "default.exr";
  const CliResult r = runCli("render --width 32 --height 24 --aovs -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(CliInfo, ReportsTriangleCountAndTreeStatistics) {
  TempDir dir("info");
  const auto mesh = dir.write("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const CliResult r = runCli("info " + mesh.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("triangles:  2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("SAH cost"), std::string::npos) << r.output;
}

struct RayRecord {
  float ox, oy, oz, dx, dy, dz, tMin, tMax;
};
struct HitRecord {
  float t, u, v;
  std::uint32_t id;
};

template <typename T>
std::vector<T> readRecords(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<T> records(bytes.size() / sizeof(T));
  std::memcpy(records.data(), bytes.data(), records.size() * sizeof(T));
  return records;
}

// Three unit triangles side by side at z = 0, one a degenerate sliver that must keep its id.
constexpr const char* kStripObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    "v 2 0 0\nv 3 0 0\nv 2 1 0\n"
    "v 5 0 0\nv 5 0 0\nv 5 1 0\n"
    "v 10 0 0\nv 11 0 0\nv 10 1 0\n"
    "f 1 2 3\nf 4 5 6\nf 7 8 9\nf 10 11 12\n";

TEST(CliRays, HitIdsFollowTheFileOrder) {
  TempDir dir("rays");
  const auto mesh = dir.write("strip.obj", kStripObj);
  const std::vector<RayRecord> rays = {
      {0.25f, 0.25f, 1, 0, 0, -1, 0, INFINITY},   // triangle 0
      {2.25f, 0.25f, 1, 0, 0, -1, 0, INFINITY},   // triangle 1
      {10.25f, 0.25f, 1, 0, 0, -1, 0, INFINITY},  // triangle 3 (2 is degenerate)
      {7.0f, 7.0f, 1, 0, 0, -1, 0, INFINITY},     // miss
      {0.25f, 0.25f, 1, 0, 0, -1, 0, 0.5f},       // hit beyond tMax: miss
  };
  const auto in = dir.path() / "rays.bin";
  std::ofstream(in, std::ios::binary)
      .write(reinterpret_cast<const char*>(rays.data()), rays.size() * sizeof(RayRecord));
  const auto out = dir.path() / "hits.bin";
  const CliResult r = runCli("rays " + mesh.string() + " --in " + in.string() + " --out " +
                             out.string() + " --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("Mrays/s"), std::string::npos) << r.output;
  const auto hits = readRecords<HitRecord>(out);
  ASSERT_EQ(hits.size(), rays.size());
  EXPECT_EQ(hits[0].id, 0u);
  EXPECT_EQ(hits[1].id, 1u);
  EXPECT_EQ(hits[2].id, 3u);
  EXPECT_FLOAT_EQ(hits[0].t, 1.0f);
  EXPECT_FLOAT_EQ(hits[0].u, 0.25f);
  EXPECT_FLOAT_EQ(hits[0].v, 0.25f);
  for (int i : {3, 4}) {
    EXPECT_EQ(hits[i].id, 0xFFFFFFFFu) << "ray " << i;
    EXPECT_TRUE(std::isinf(hits[i].t)) << "ray " << i;
  }

  const auto occ = dir.path() / "occ.bin";
  const CliResult o = runCli("rays " + mesh.string() + " --in " + in.string() + " --out " +
                             occ.string() + " --occluded");
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const auto bytes = readRecords<std::uint8_t>(occ);
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{1, 1, 1, 0, 0}));
}

/// Oblique rays, which the kd-tree traces as streams (several rays in turn), get the same bytes as
/// brute force, which tests them one at a time. (2,000 small triangles: with 300 larger ones, a
/// stream that took the wrong side of one-sided nodes still gave the same answers.)
TEST(CliRays, StreamedKdTreeAnswersMatchBruteForceBitForBit) {
  TempDir dir("rays-stream");
  std::string obj;
  std::mt19937 rng(61);
  std::uniform_real_distribution<float> u(0.0f, 4.0f), d(-1.0f, 1.0f);
  for (int i = 0; i < 2000; ++i) {
    const float x = u(rng), y = u(rng), z = u(rng);
    for (int k = 0; k < 3; ++k)
      obj += "v " + std::to_string(x + d(rng) * 0.1f) + " " + std::to_string(y + d(rng) * 0.1f) +
             " " + std::to_string(z + d(rng) * 0.1f) + "\n";
    obj += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) + " " +
           std::to_string(3 * i + 3) + "\n";
  }
  const auto mesh = dir.write("soup.obj", obj);
  std::vector<RayRecord> rays(5000);
  for (RayRecord& r : rays) r = {u(rng), u(rng), u(rng), d(rng), d(rng), d(rng), 0, INFINITY};
  const auto in = dir.path() / "rays.bin";
  std::ofstream(in, std::ios::binary)
      .write(reinterpret_cast<const char*>(rays.data()), rays.size() * sizeof(RayRecord));
  for (const char* flag : {"", " --occluded"}) {
    const auto kd = dir.path() / "kd.bin", brute = dir.path() / "brute.bin";
    const std::string common = "rays " + mesh.string() + " --in " + in.string() + flag;
    const CliResult a = runCli(common + " --out " + kd.string() + " --threads 2");
    const CliResult b = runCli(common + " --out " + brute.string() + " --accel brute");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    const auto kdBytes = readRecords<std::uint8_t>(kd),
               bruteBytes = readRecords<std::uint8_t>(brute);
    EXPECT_EQ(kdBytes, bruteBytes) << "flags '" << flag << "'";
    std::size_t hitCount = 0;
    if (*flag)
      for (std::uint8_t b : kdBytes) hitCount += b;
    else
      for (const HitRecord& h : readRecords<HitRecord>(kd)) hitCount += h.id != 0xFFFFFFFFu;
    EXPECT_GT(hitCount, rays.size() / 10) << "flags '" << flag << "': too few hits to tell";
  }
}

TEST(CliRays, TruncatedRayFileIsRefused) {
  TempDir dir("rays-bad");
  const auto mesh = dir.write("strip.obj", kStripObj);
  const auto in = dir.write("rays.bin", "0123456789");
  const auto out = dir.path() / "hits.bin";
  const CliResult r =
      runCli("rays " + mesh.string() + " --in " + in.string() + " --out " + out.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("rays.bin"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace kdtrace::testing
