#include "kdtrace/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "kdtrace/error.h"
#include "render/adaptive.h"
#include "render/camera_rays.h"
#include "render/pixel_rays.h"
#include "render/sampler.h"
#include "render/thread_pool.h"
#include "render/tiling.h"
#include "render/whitted.h"

namespace kdtrace {
namespace {

/// Everything a worker needs to render one tile.
struct TileRenderer {
  const Scene& scene;
  const SceneGeometry& geometry;
  const RenderSettings& settings;
  const CameraFrame& frame;
  const WhittedIntegrator& integrator;
  const RenderControl& control;
  Image& image;

  bool cancelled() const { return control.cancel && control.cancel->load(); }

  glm::vec3 sample(int x, int y, int s, RayCounts& counts) const {
    return tracePixelSample(settings, frame, integrator, x, y, s, counts);
  }

  glm::vec3 pixel(int x, int y, RayCounts& counts) const {
    glm::vec3 sum(0.0f);
    for (int s = 0; s < settings.spp; ++s) sum += sample(x, y, s, counts);
    return sum / float(settings.spp);  // box filter
  }

  void aovs(int x, int y, RayCounts& counts) const {
    tracePixelAovs(frame, geometry, image, x, y, counts);
  }

  void tile(const TileRect& r, RayCounts& counts) const {
    if (settings.aa == AaPattern::Adaptive) {
      const auto trace = [&](int x, int y, int s) { return sample(x, y, s, counts); };
      if (!adaptiveTile(
              r, image.width, image.height, settings, trace, [&] { return cancelled(); }, image))
        return;
      for (int y = r.y0; y < r.y1 && settings.aovs; ++y)
        for (int x = r.x0; x < r.x1; ++x) aovs(x, y, counts);
      return;
    }
    for (int y = r.y0; y < r.y1; ++y) {
      if (cancelled()) return;
      for (int x = r.x0; x < r.x1; ++x) {
        image.at(x, y) = pixel(x, y, counts);
        if (settings.aovs) aovs(x, y, counts);
      }
    }
  }
};

}  // namespace

RenderResult render(const Scene& scene, const SceneGeometry& geometry,
                    const RenderSettings& settings, const RenderControl& control) {
  const auto start = std::chrono::steady_clock::now();
  // 0 means the camera's size; a negative value stays and is refused by validate().
  const int width = settings.width != 0 ? settings.width : scene.camera.width;
  const int height = settings.height != 0 ? settings.height : scene.camera.height;
  validate(settings, width, height);
  validateCrop(settings.crop, width, height);
  // Rays in the geometry's scene-local coordinates (SceneGeometry::origin).
  const CameraFrame frame = makeCameraFrame(geometry.toLocal(scene.camera), width, height);

  RenderResult result;
  // With a target, pixels land there as tiles finish, so tileDone may read them (the viewer).
  Image& image = control.target ? *control.target : result.image;
  image = Image{};
  image.width = width;
  image.height = height;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  image.rgb.assign(pixels, settings.crop.empty() ? scene.background : glm::vec3(0.0f));
  if (settings.aovs) {
    image.depth.assign(pixels, std::numeric_limits<float>::infinity());
    image.normal.assign(pixels, glm::vec3(0.0f));
    image.primId.assign(pixels, kdt::kNoHit);
  }

  const TileGrid grid = makeTileGrid(width, height, settings.tileSize);
  const std::vector<TileRect> tiles = tilesToRender(grid, settings.crop);
  const int tileCount = int(tiles.size());
  const int threads = resolveThreadCount(settings.threads, tileCount);
  const WhittedIntegrator integrator(scene, geometry, settings.maxDepth,
                                     {settings.skipZeroContribution, settings.minWeight});
  const TileRenderer renderer{scene, geometry, settings, frame, integrator, control, image};
  std::vector<RayCounts> perThread(static_cast<std::size_t>(threads));
  std::atomic<int> tilesDone{0};
  std::atomic<std::uint64_t> raysSoFar{0};

  const bool complete = runPool(tileCount, threads, control.cancel, [&](int tile, int worker) {
    RayCounts counts;
    const TileRect rect = tiles[std::size_t(tile)];
    renderer.tile(rect, counts);
    perThread[std::size_t(worker)] += counts;
    if (renderer.cancelled()) return;  // the tile may be unfinished: report it as not done
    const int done = tilesDone.fetch_add(1) + 1;
    const std::uint64_t rays = raysSoFar.fetch_add(counts.total()) + counts.total();
    if (control.tileDone) control.tileDone(rect);
    if (control.progress) control.progress(done, tileCount, rays);
  });

  for (const RayCounts& c : perThread) result.rays += c;
  if (control.target) result.image = *control.target;
  result.cancelled = !complete || tilesDone.load() < tileCount;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace kdtrace
