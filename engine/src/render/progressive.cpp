#include "kdtrace/progressive.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <utility>
#include <vector>

#include "render/adaptive.h"
#include "render/camera_rays.h"
#include "render/pixel_rays.h"
#include "render/sampler.h"
#include "render/thread_pool.h"
#include "render/tiling.h"
#include "render/whitted.h"

namespace kdtrace {
namespace {

/// An adaptive pixel between passes. `decided` turns true once a Probe pixel has its probe
/// samples and Mitchell's test has chosen Full or None for it.
struct AdaptivePixel {
  glm::vec3 lo{0.0f}, hi{0.0f};
  int n = 0;
  Refinement refinement = Refinement::None;
  bool pending = true;  ///< the refinement is not computed yet (first pass just done)
  bool decided = false;
};

TileRect expanded(const TileRect& r, int width, int height) {
  return {std::max(0, r.x0 - 1), std::max(0, r.y0 - 1), std::min(width, r.x1 + 1),
          std::min(height, r.y1 + 1)};
}

bool inside(const TileRect& r, int x, int y) {
  return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
}

}  // namespace

struct ProgressiveRender::Impl {
  const Scene& scene;
  const SceneGeometry& geometry;
  RenderSettings settings;
  int width, height;
  CameraFrame frame;
  WhittedIntegrator integrator;
  TileRect region;  ///< the crop, or the whole image
  TileGrid grid;
  std::vector<glm::vec3> sum, nextSum;
  std::vector<FirstPass> first;  ///< adaptive: the first samples of region and apron
  std::vector<AdaptivePixel> adaptive, nextAdaptive;
  int done = 0;
  Image image;
  RayCounts rays;
  double seconds = 0.0;

  Impl(const Scene& s, const SceneGeometry& g, const RenderSettings& rs, int w, int h)
      : scene(s),
        geometry(g),
        settings(rs),
        width(w),
        height(h),
        frame(makeCameraFrame(g.toLocal(s.camera), w, h)),
        integrator(s, g, rs.maxDepth, {rs.skipZeroContribution, rs.minWeight}),
        region(rs.crop.empty() ? TileRect{0, 0, w, h} : rs.crop),
        grid(makeTileGrid(w, h, rs.tileSize)) {}

  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + x; }
  bool isAdaptive() const { return settings.aa == AaPattern::Adaptive; }
  int firstSamples() const { return std::min(settings.spp, kAdaptiveFirstSamples); }

  /// Exactly what render() traces for sample s of pixel (x, y).
  glm::vec3 sample(int x, int y, int s, RayCounts& counts) const {
    return tracePixelSample(settings, frame, integrator, x, y, s, counts);
  }

  void aovs(int x, int y, RayCounts& counts) {
    tracePixelAovs(frame, geometry, image, x, y, counts);
  }

  /// Samples [a, b) of the pixels of `r` added to the previous sums.
  template <typename Cancelled>
  bool uniformTile(const TileRect& r, int a, int b, Cancelled&& cancelled, RayCounts& counts) {
    for (int y = r.y0; y < r.y1; ++y) {
      if (cancelled()) return false;
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t i = index(x, y);
        glm::vec3 s = a == 0 ? glm::vec3(0.0f) : sum[i];
        for (int k = a; k < b; ++k) s += sample(x, y, k, counts);
        nextSum[i] = s;
        if (a == 0 && settings.aovs) aovs(x, y, counts);
      }
    }
    return true;
  }

  /// The adaptive first pass over `r` (a tile of the region grown by its apron).
  template <typename Cancelled>
  bool adaptiveFirstTile(const TileRect& r, Cancelled&& cancelled, RayCounts& counts) {
    const auto trace = [&](int x, int y, int s) { return sample(x, y, s, counts); };
    std::vector<FirstPass> block;
    if (!firstPass(r.x0, r.y0, r.x1, r.y1, firstSamples(), trace, cancelled, block)) return false;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t i = index(x, y);
        const FirstPass& f = block[std::size_t(y - r.y0) * (r.x1 - r.x0) + (x - r.x0)];
        first[i] = f;
        if (!inside(region, x, y)) continue;
        nextSum[i] = f.sum;
        nextAdaptive[i] = AdaptivePixel{f.lo, f.hi, firstSamples()};
        if (settings.aovs) aovs(x, y, counts);
      }
    return true;
  }

  /// Mitchell's refinement of one pixel continued up to sample index b, as adaptiveTile() does it.
  void adaptivePixel(int x, int y, int b, RayCounts& counts) {
    const std::size_t i = index(x, y);
    AdaptivePixel p = adaptive[i];
    glm::vec3 s = sum[i];
    const int probe = std::min(settings.spp, 2 * firstSamples());
    if (p.pending) {
      p.pending = false;
      p.refinement = firstSamples() < settings.spp
                         ? kdtrace::refinement(first, width, height, x, y, firstSamples(),
                                               settings.aaThreshold)
                         : Refinement::None;
    }
    while (p.refinement == Refinement::Probe && !p.decided && p.n < std::min(b, probe)) {
      const glm::vec3 c = sample(x, y, p.n++, counts);
      s += c;
      p.lo = glm::min(p.lo, c);
      p.hi = glm::max(p.hi, c);
      if (p.n == probe) {
        p.decided = true;
        if (samplesDisagree(p.lo, p.hi, settings.aaThreshold)) p.refinement = Refinement::Full;
      }
    }
    if (p.refinement == Refinement::Full)
      for (; p.n < b; ++p.n) s += sample(x, y, p.n, counts);
    nextSum[i] = s;
    nextAdaptive[i] = p;
  }

  template <typename Cancelled>
  bool adaptiveTile(const TileRect& r, int b, Cancelled&& cancelled, RayCounts& counts) {
    for (int y = r.y0; y < r.y1; ++y) {
      if (cancelled()) return false;
      for (int x = r.x0; x < r.x1; ++x) adaptivePixel(x, y, b, counts);
    }
    return true;
  }

  void resolveImage() {
    for (int y = region.y0; y < region.y1; ++y)
      for (int x = region.x0; x < region.x1; ++x) {
        const std::size_t i = index(x, y);
        const int n = isAdaptive() ? adaptive[i].n : done;
        image.at(x, y) = sum[i] / float(n);  // box filter, as render() divides
      }
  }

  PassResult run(int samples, const RenderControl& control,
                 std::optional<Clock::time_point> deadline);
};

PassResult ProgressiveRender::Impl::run(int samples, const RenderControl& control,
                                        std::optional<Clock::time_point> deadline) {
  const auto start = Clock::now();
  PassResult result{done, done, {}, 0.0, false};
  if (done >= settings.spp) return result;
  const int a = done;
  int b = std::min(settings.spp, a + std::max(samples, 1));
  const bool adaptiveFirst = isAdaptive() && a == 0;
  if (adaptiveFirst) b = firstSamples();
  const std::vector<TileRect> tiles =
      tilesToRender(grid, adaptiveFirst ? expanded(region, width, height) : region);
  const int tileCount = int(tiles.size());
  const int threads = resolveThreadCount(settings.threads, tileCount);
  std::vector<RayCounts> perThread(static_cast<std::size_t>(threads));
  std::atomic<bool> stop{false};
  std::atomic<int> tilesDone{0};
  std::atomic<std::uint64_t> raysSoFar{0};
  const auto cancelled = [&] {
    if (stop.load(std::memory_order_relaxed)) return true;
    if ((control.cancel && control.cancel->load()) || (deadline && Clock::now() > *deadline))
      stop.store(true);
    return stop.load();
  };
  const bool complete = runPool(tileCount, threads, &stop, [&](int tile, int worker) {
    RayCounts counts;
    const TileRect& r = tiles[std::size_t(tile)];
    const bool ok = adaptiveFirst  ? adaptiveFirstTile(r, cancelled, counts)
                    : isAdaptive() ? adaptiveTile(r, b, cancelled, counts)
                                   : uniformTile(r, a, b, cancelled, counts);
    perThread[std::size_t(worker)] += counts;
    if (!ok) return;
    const int finished = tilesDone.fetch_add(1) + 1;
    const std::uint64_t raysNow = raysSoFar.fetch_add(counts.total()) + counts.total();
    if (control.tileDone) control.tileDone(r);
    if (control.progress) control.progress(finished, tileCount, raysNow);
  });
  for (const RayCounts& c : perThread) result.rays += c;
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.cancelled = !complete || stop.load() || tilesDone.load() < tileCount;
  if (result.cancelled) return result;
  std::swap(sum, nextSum);
  std::swap(adaptive, nextAdaptive);
  done = b;
  resolveImage();
  rays += result.rays;
  seconds += result.seconds;
  result.samplesAfter = done;
  return result;
}

ProgressiveRender::ProgressiveRender(const Scene& scene, const SceneGeometry& geometry,
                                     const RenderSettings& settings) {
  const int width = settings.width != 0 ? settings.width : scene.camera.width;
  const int height = settings.height != 0 ? settings.height : scene.camera.height;
  validate(settings, width, height);
  validateCrop(settings.crop, width, height);
  impl_ = std::make_unique<Impl>(scene, geometry, settings, width, height);
  Impl& m = *impl_;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  m.image.width = width;
  m.image.height = height;
  m.image.rgb.assign(pixels, settings.crop.empty() ? scene.background : glm::vec3(0.0f));
  if (settings.aovs) {
    m.image.depth.assign(pixels, std::numeric_limits<float>::infinity());
    m.image.normal.assign(pixels, glm::vec3(0.0f));
    m.image.primId.assign(pixels, kdt::kNoHit);
  }
  m.sum.assign(pixels, glm::vec3(0.0f));
  m.nextSum.assign(pixels, glm::vec3(0.0f));
  if (m.isAdaptive()) {
    m.first.assign(pixels, FirstPass{});
    m.adaptive.assign(pixels, AdaptivePixel{});
    m.nextAdaptive.assign(pixels, AdaptivePixel{});
  }
}

ProgressiveRender::~ProgressiveRender() = default;

PassResult ProgressiveRender::pass(int samples, const RenderControl& control,
                                   std::optional<Clock::time_point> deadline) {
  return impl_->run(samples, control, deadline);
}

int ProgressiveRender::samplesDone() const {
  return impl_->done;
}
int ProgressiveRender::spp() const {
  return impl_->settings.spp;
}
const Image& ProgressiveRender::image() const {
  return impl_->image;
}
RayCounts ProgressiveRender::rays() const {
  return impl_->rays;
}
double ProgressiveRender::seconds() const {
  return impl_->seconds;
}

}  // namespace kdtrace
