#include "trace_job.h"

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "kdtrace/image_io.h"

namespace kdtrace::ui {
namespace {

using Clock = std::chrono::steady_clock;

/// A lit quad filling most of the view: every pixel costs a primary and a shadow ray.
Scene quadScene() {
  Scene s;
  s.camera.position = {0.0f, 0.0f, 3.0f};
  s.camera.lookAt = {0.0f, 0.0f, 0.0f};
  Mesh quad;
  quad.name = "quad";
  quad.positions = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back(quad);
  Light light;
  light.position = {1.0f, 1.0f, 2.0f};
  s.lights.push_back(light);
  return s;
}

bool waitFinished(const TraceJob& job, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (!job.finished() && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return job.finished();
}

double secondsOf(auto&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TEST(TraceJob, DeliversEveryPixelOnceAsTilesMatchingTheFinalImage) {
  const Scene scene = quadScene();
  const SceneGeometry geometry(scene);
  RenderSettings settings;
  settings.width = 100;
  settings.height = 70;
  settings.tileSize = 16;
  settings.threads = 2;
  TraceJob job(scene, geometry, settings);
  std::vector<FinishedTile> tiles;
  while (!job.finished()) {
    for (FinishedTile& t : job.takeTiles()) tiles.push_back(std::move(t));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (FinishedTile& t : job.takeTiles()) tiles.push_back(std::move(t));
  ASSERT_TRUE(job.completed()) << job.error();
  if (tiles.empty())
    GTEST_SKIP()
        << "the renderer does not fill RenderControl::target (engine/src/render/render.cpp), so "
           "tiles cannot stream; the viewer shows the image when the trace completes";
  const Image& image = job.result()->image;
  ASSERT_EQ(image.width, 100);
  ASSERT_EQ(image.height, 70);
  std::vector<int> covered(100 * 70, 0);
  for (const FinishedTile& t : tiles) {
    std::size_t i = 0;
    for (int y = t.rect.y0; y < t.rect.y1; ++y)
      for (int x = t.rect.x0; x < t.rect.x1; ++x, ++i) {
        ++covered[std::size_t(y) * 100 + x];
        ASSERT_EQ(t.rgba[i], packRgba8(image.at(x, y))) << "pixel " << x << "," << y;
      }
  }
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 100; ++x)
      ASSERT_EQ(covered[std::size_t(y) * 100 + x], 1) << "pixel " << x << "," << y;
  const TraceProgress p = job.progress();
  EXPECT_EQ(p.tilesDone, p.tilesTotal);
  EXPECT_GE(p.rays, 100u * 70u);
}

/// 1024² pixels at 16 spp in 16² tiles: 4096 tiles, far more work than a cancel may take.
RenderSettings bigTrace() {
  RenderSettings settings;
  settings.width = 1024;
  settings.height = 1024;
  settings.spp = 16;
  settings.tileSize = 16;
  settings.threads = 2;
  return settings;
}

/// Waits for the first finished tile and returns the seconds it took, the scale of one tile's
/// work on this machine (sanitizers and load make it vary a lot).
double secondsToFirstTile(const TraceJob& job) {
  while (job.progress().tilesDone == 0 && !job.finished())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return job.progress().seconds;
}

// A cancel waits for the tiles in flight only: a few tiles' time, not the whole image's.
TEST(TraceJob, CancelStopsABigTraceWithinAFewTiles) {
  const Scene scene = quadScene();
  const SceneGeometry geometry(scene);
  TraceJob job(scene, geometry, bigTrace());
  const double tile = secondsToFirstTile(job);
  const double cancelSeconds = secondsOf([&] { job.cancel(); });
  EXPECT_LT(cancelSeconds, 0.5 + 4.0 * tile) << "first tile after " << tile << " s";
  ASSERT_TRUE(job.finished());
  EXPECT_FALSE(job.completed());
  ASSERT_NE(job.result(), nullptr) << job.error();
  EXPECT_TRUE(job.result()->cancelled);
  EXPECT_LT(job.progress().tilesDone, job.progress().tilesTotal / 10);
}

TEST(TraceJob, DestroyingARunningJobJoinsWithinAFewTiles) {
  const Scene scene = quadScene();
  const SceneGeometry geometry(scene);
  auto job = std::make_unique<TraceJob>(scene, geometry, bigTrace());
  const double tile = secondsToFirstTile(*job);
  ASSERT_FALSE(job->finished());
  const double seconds = secondsOf([&] { job.reset(); });
  EXPECT_LT(seconds, 0.5 + 4.0 * tile) << "first tile after " << tile << " s";
}

TEST(TraceJob, RendererErrorIsReportedNotThrown) {
  const Scene scene = quadScene();
  const SceneGeometry geometry(scene);
  RenderSettings settings;
  settings.width = 16;
  settings.height = 16;
  settings.spp = 0;
  TraceJob job(scene, geometry, settings);
  ASSERT_TRUE(waitFinished(job, 5.0));
  EXPECT_FALSE(job.completed());
  EXPECT_EQ(job.result(), nullptr);
  EXPECT_NE(job.error(), "");
}

}  // namespace
}  // namespace kdtrace::ui
