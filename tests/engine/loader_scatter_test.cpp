// "scatter" objects: instances on a surface, uniform over its area, rotated about +Y, scaled in a
// range, kept off slopes, and the same on every platform (the first placements of a fixed scene
// are written below).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "loader_test_util.h"
#include "scene/scatter.h"

namespace kdtrace {
namespace {

using testing::expectInputError;
using testing::ScratchDir;

/// Two +Y-facing triangles in y = 0 sharing the edge x = 1: area 1 at x in [0, 1], area 3 at x in
/// [1, 4].
const std::string kUnequalHalves =
    "v 0 0 0\nv 1 0 0\nv 0 0 -2\nv 4 0 0\nv 1 0 -2\nf 1 2 3\nf 2 4 5\n";
/// A flat triangle at x in [0, 1] and one at x in [2, 3] rising 60° from the horizontal.
const std::string kFlatAndSteep =
    "v 0 0 0\nv 1 0 0\nv 0 0 -1\nv 2 0 0\nv 3 1.7320508 0\nv 2 0 -1\nf 1 2 3\nf 4 5 6\n";

Scene scatterScene(const ScratchDir& dir, const std::string& obj, const std::string& scatter,
                   const std::string& groundTransform = "{}") {
  dir.write("ground.obj", obj);
  return loadScene(dir.write("scene.json", R"({"objects": [
    {"name": "ground", "mesh": "ground.obj", "transform": )" +
                                               groundTransform + R"(},
    {"name": "marker", "shape": "box", "size": 0.01},
    {"scatter": {"of": "marker", "on": "ground", )" +
                                               scatter + R"(}}]})"));
}

/// The scatter's placements: the instances after the marker's own (instances[0]).
std::vector<glm::mat4> placements(const Scene& s) {
  std::vector<glm::mat4> out;
  for (std::size_t i = 1; i < s.instances.size(); ++i) out.push_back(s.instances[i].objectToWorld);
  return out;
}

struct Pinned {
  glm::vec3 position;
  float m00, m20, scale;  ///< s·cos θ, −s·sin θ, s
};

// Computed by a separate transcription of the documented algorithm (splitmix64, doubles from the
// top 53 bits, area table, folded barycentrics, disc rejection): equal on every platform.
TEST(LoaderScatter, FirstPlacementsOfAFixedSceneAreTheSameOnEveryPlatform) {
  ScratchDir dir;
  const Scene s = scatterScene(dir, kUnequalHalves,
                               R"("count": 3, "seed": 7, "rotate": true, "scale": [0.5, 1.5])");
  const std::vector<Pinned> expected = {
      {{1.0503648519515991f, 0.0f, -1.8015214204788208f},
       0.6501160860061646f,
       0.3728226125240326f,
       0.7494315505027771f},
      {{1.9842301607131958f, 0.0f, -0.2685166001319885f},
       -0.31244200468063354f,
       1.4260478019714355f,
       1.4598740339279175f},
      {{1.3860046863555908f, 0.0f, -0.27198466658592224f},
       0.10427416115999222f,
       -0.8197559714317322f,
       0.8263612985610962f},
  };
  const std::vector<glm::mat4> got = placements(s);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE("placement " + std::to_string(i));
    EXPECT_EQ(glm::vec3(got[i][3]), expected[i].position);
    EXPECT_EQ(got[i][0][0], expected[i].m00);
    EXPECT_EQ(got[i][0][2], expected[i].m20);
    EXPECT_EQ(got[i][1][1], expected[i].scale);
    EXPECT_EQ(got[i][2][2], expected[i].m00) << "a rotation about +Y";
    EXPECT_EQ(got[i][2][0], -expected[i].m20);
  }
}

TEST(LoaderScatter, PointsAreUniformOverTheArea) {
  ScratchDir dir;
  const int n = 20000;
  for (int seed : {1, 2}) {
    const Scene s =
        scatterScene(dir, kUnequalHalves, R"("count": 20000, "seed": )" + std::to_string(seed));
    int small = 0;
    for (const glm::mat4& m : placements(s)) {
      const glm::vec3 p(m[3]);
      ASSERT_EQ(p.y, 0.0f);
      // Inside one of the two triangles: x in [0, 4], z in [-2, 0], under the hypotenuses.
      const bool left = p.x <= 1.0f && p.x >= 0.0f && p.z >= -2.0f + 2.0f * p.x - 1e-5f;
      const bool right = p.x >= 1.0f && p.x <= 4.0f && p.z >= -2.0f + 2.0f * (p.x - 1) / 3 - 1e-5f;
      ASSERT_TRUE((left || right) && p.z <= 0.0f)
          << "seed " << seed << ": off the surface " << p.x << ", " << p.z;
      small += p.x < 1.0f;
    }
    // Binomial(n, 1/4): standard deviation sqrt(n · 1/4 · 3/4) ≈ 61; 5 of them.
    const double sd = std::sqrt(n * 0.25 * 0.75);
    EXPECT_NEAR(small, n * 0.25, 5 * sd) << "seed " << seed;
  }
}

TEST(LoaderScatter, MaxSlopeKeepsPointsOffSteeperTriangles) {
  ScratchDir dir;
  for (const char* slope : {"30", "59"}) {
    const Scene s =
        scatterScene(dir, kFlatAndSteep, std::string(R"("count": 2000, "max_slope": )") + slope);
    ASSERT_EQ(s.instances.size(), 2001u) << "max_slope " << slope;
    for (const glm::mat4& m : placements(s)) ASSERT_LT(m[3].x, 1.5f) << "max_slope " << slope;
  }
  const Scene all = scatterScene(dir, kFlatAndSteep, R"("count": 2000, "max_slope": 61)");
  int steep = 0;
  for (const glm::mat4& m : placements(all)) steep += m[3].x > 1.5f;
  EXPECT_GT(steep, 1000) << "at 61° the 60° triangle (twice the flat one's area) takes its share";
}

TEST(LoaderScatter, ScalesStayInTheRangeAndSpanIt) {
  ScratchDir dir;
  const Scene s = scatterScene(dir, kUnequalHalves, R"("count": 5000, "scale": [0.25, 2])");
  float lo = 10.0f, hi = 0.0f;
  for (const glm::mat4& m : placements(s)) {
    const float k = m[1][1];
    ASSERT_GE(k, 0.25f);
    ASSERT_LE(k, 2.0f);
    EXPECT_EQ(glm::mat3(m), glm::mat3(k)) << "no rotation without \"rotate\"";
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  EXPECT_LT(lo, 0.26f);
  EXPECT_GT(hi, 1.99f);
  const Scene one = scatterScene(dir, kUnequalHalves, R"("count": 10, "scale": 3)");
  for (const glm::mat4& m : placements(one)) EXPECT_EQ(glm::mat3(m), glm::mat3(3.0f));
}

TEST(LoaderScatter, RotationsAreAboutYAndUniformInAngle) {
  ScratchDir dir;
  const int n = 8000;
  const Scene s = scatterScene(dir, kUnequalHalves, R"("count": 8000, "rotate": true, "seed": 11)");
  int quadrant[4] = {0, 0, 0, 0};
  for (const glm::mat4& m : placements(s)) {
    EXPECT_EQ(m[1], glm::vec4(0, 1, 0, 0));
    EXPECT_NEAR(m[0][0] * m[0][0] + m[0][2] * m[0][2], 1.0f, 1e-6f);
    const float c = m[0][0], sn = -m[0][2];
    ++quadrant[(c >= 0 ? 0 : 1) + (sn >= 0 ? 0 : 2)];
  }
  const double sd = std::sqrt(n * 0.25 * 0.75);
  for (int q = 0; q < 4; ++q) EXPECT_NEAR(quadrant[q], n * 0.25, 5 * sd) << "quadrant " << q;
}

TEST(LoaderScatter, SeedsRepeatAndDiffer) {
  ScratchDir dir;
  const auto run = [&](int seed) {
    return placements(scatterScene(
        dir, kUnequalHalves, R"("count": 50, "rotate": true, "seed": )" + std::to_string(seed)));
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(LoaderScatter, TheSurfaceIsTheOnObjectsWorldTrianglesInstancedOrNot) {
  ScratchDir dir;
  dir.write("ground.obj", kUnequalHalves);
  const Scene s = loadScene(dir.write("scene.json", R"({"objects": [
    {"name": "ground", "mesh": "ground.obj", "transform": {"translate": [0, 5, 0]}},
    {"instance_of": "ground", "transform": {"translate": [0, -5, 0]}},
    {"name": "marker", "shape": "box"},
    {"scatter": {"of": "marker", "on": "ground", "count": 100}}]})"));
  ASSERT_EQ(s.instances.size(), 2u + 1 + 100);
  for (std::size_t i = 3; i < s.instances.size(); ++i)
    EXPECT_EQ(s.instances[i].objectToWorld[3].y, 5.0f) << "the named object's placement only";
}

TEST(LoaderScatter, BadScattersNameTheFileAndTheJsonPath) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {R"("count": 5, "max_slope": 0, "of": "marker", "on": "steep")",
       {"objects[3].scatter.max_slope", "no triangle of \"steep\" is within it"}},
      {R"("count": 50, "max_slope": 10, "of": "marker", "on": "mostly steep")",
       {"objects[3].scatter: placed ", " of 50 instances in 5000 attempts", "max_slope"}},
      {R"("count": 5, "of": "marker", "on": "nowhere")",
       {"objects[3].scatter.on", "no object is named \"nowhere\""}},
      {R"("count": 5, "of": "nothing", "on": "steep")",
       {"objects[3].scatter.of", "no object is named \"nothing\""}},
      {R"("count": 5, "of": "marker", "on": "line")", {"objects[3].scatter.on", "no surface area"}},
      {R"("count": 0, "of": "marker", "on": "steep")", {"objects[3].scatter.count"}},
      {R"("count": 5, "scale": [2, 1], "of": "marker", "on": "steep")",
       {"objects[3].scatter.scale"}},
      {R"("count": 5, "max_slope": 200, "of": "marker", "on": "steep")",
       {"objects[3].scatter.max_slope"}},
      {R"("count": 5, "on": "steep")", {"objects[3].scatter", "missing required key \"of\""}},
      {R"("count": 5, "of": "marker", "on": "steep", "spin": 1)",
       {"objects[3].scatter", "unknown key \"spin\""}},
  };
  for (const auto& [scatter, fragments] : cases) {
    SCOPED_TRACE(scatter);
    ScratchDir dir;
    dir.write("steep.obj", "v 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
    // A needle: its one triangle has no area (and is dropped as degenerate).
    dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    // A level triangle of area 0.0005 beside a vertical one of area 0.5.
    dir.write("mostly.obj",
              "v 0 0 0\nv 0 1 0\nv 0 0 1\nv 5 0 0\nv 5.01 0 0\nv 5 0 -0.1\n"
              "f 1 2 3\nf 4 5 6\n");
    expectInputError(dir.write("scene.json", R"({"objects": [
      {"name": "steep", "mesh": "steep.obj"}, {"name": "line", "mesh": "line.obj"},
      {"name": "marker", "shape": "box"}, {"scatter": {)" +
                                                 scatter + R"(}},
      {"name": "mostly steep", "mesh": "mostly.obj"}]})"),
                     fragments);
  }
}

TEST(LoaderScatter, TenThousandScatteredInstancesLoadInWellUnderASecond) {
  ScratchDir dir;
  const auto file = dir.write("scene.json", R"({"objects": [
    {"name": "hills", "terrain": {"noise": {"seed": 2}, "resolution": 256, "size": 100,
                                  "height": 10}},
    {"name": "rock", "shape": "sphere", "segments": 12},
    {"scatter": {"of": "rock", "on": "hills", "count": 10000, "rotate": true,
                 "scale": [0.2, 0.6], "max_slope": 35}}]})");
  const auto start = std::chrono::steady_clock::now();
  const Scene s = loadScene(file);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("a 10,000-instance scatter on a 256x256 terrain: loaded in %.3f s\n", seconds);
  EXPECT_EQ(s.instances.size(), 10001u);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LT(seconds, 0.5);
#endif
}

TEST(ScatterMath, PortableCosineMatchesTheLibraryClosely) {
  for (double d = 0.0; d <= 180.0; d += 0.5)
    EXPECT_NEAR(portableCosDegrees(d), std::cos(d * 3.141592653589793 / 180.0), 2e-15) << d;
}

}  // namespace
}  // namespace kdtrace
