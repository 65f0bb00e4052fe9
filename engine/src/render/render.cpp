#include "kdtrace/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "kdtrace/error.h"
#include "render/adaptive.h"
#include "render/camera_rays.h"
#include "render/pixel_rays.h"
#include "render/sample_tracer.h"
#include "render/sampler.h"
#include "render/thread_pool.h"
#include "render/tiling.h"

namespace kdtrace {
namespace {

/// A worker's reusable buffers.
struct WorkerBuffers {
  SampleList list;
  SampleBuffers tracer;
};

/// Everything a worker needs to render one tile.
struct TileRenderer {
  const SceneGeometry& geometry;
  const RenderSettings& settings;
  const CameraFrame& frame;
  const SampleTracer& tracer;
  const RenderControl& control;
  Image& image;

  bool cancelled() const { return control.cancel && control.cancel->load(); }

  void aovs(int x, int y, RayCounts& counts) const {
    tracePixelAovs(frame, geometry, image, x, y, counts);
  }

  void tile(const TileRect& r, RayCounts& counts, WorkerBuffers& buffers) const {
    const std::function<bool()> stop = [&] { return cancelled(); };
    const auto traceAll = [&](SampleList& list) {
      return tracer.trace(list, counts, buffers.tracer, stop);
    };
    if (settings.aa == AaPattern::Adaptive) {
      if (!adaptiveTile(r, image.width, image.height, settings, traceAll, buffers.list, image))
        return;
    } else {
      // Pixel-major, a pixel's samples consecutive: four samples of a pixel, or with one sample
      // four neighbouring pixels, form a packet.
      SampleList& list = buffers.list;
      list.clear();
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x)
          for (int s = 0; s < settings.spp; ++s) list.add(x, y, s);
      if (!traceAll(list)) return;
      for (std::size_t i = 0; i < list.samples.size(); i += std::size_t(settings.spp)) {
        glm::vec3 sum(0.0f);
        for (int s = 0; s < settings.spp; ++s) sum += list.radiance[i + std::size_t(s)];
        image.at(list.samples[i].x, list.samples[i].y) = sum / float(settings.spp);  // box filter
      }
    }
    for (int y = r.y0; y < r.y1 && settings.aovs; ++y)
      for (int x = r.x0; x < r.x1; ++x) aovs(x, y, counts);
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
    image.instanceId.assign(pixels, SurfaceHit::kNotInstanced);
  }

  const TileGrid grid = makeTileGrid(width, height, settings.tileSize);
  const std::vector<TileRect> tiles = tilesToRender(grid, settings.crop);
  const int tileCount = int(tiles.size());
  const int threads = resolveThreadCount(settings.threads, tileCount);
  const SampleTracer tracer(scene, geometry, settings, frame);
  const TileRenderer renderer{geometry, settings, frame, tracer, control, image};
  std::vector<RayCounts> perThread(static_cast<std::size_t>(threads));
  std::vector<WorkerBuffers> buffers(static_cast<std::size_t>(threads));
  std::atomic<int> tilesDone{0};
  std::atomic<std::uint64_t> raysSoFar{0};

  const bool complete = runPool(tileCount, threads, control.cancel, [&](int tile, int worker) {
    RayCounts counts;
    const TileRect rect = tiles[std::size_t(tile)];
    renderer.tile(rect, counts, buffers[std::size_t(worker)]);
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
