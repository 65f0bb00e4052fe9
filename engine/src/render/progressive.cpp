#include "kdtrace/progressive.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "render/adaptive.h"
#include "render/camera_rays.h"
#include "render/pixel_rays.h"
#include "render/sample_tracer.h"
#include "render/sampler.h"
#include "render/thread_pool.h"
#include "render/tiling.h"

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

/// A worker's reusable buffers.
struct WorkerBuffers {
  SampleList list;
  SampleBuffers tracer;
};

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
  SampleTracer tracer;
  std::vector<WorkerBuffers> buffers;  ///< per worker, kept between passes
  TileRect region;                     ///< the crop, or the whole image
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
        tracer(s, g, settings, frame),
        region(rs.crop.empty() ? TileRect{0, 0, w, h} : rs.crop),
        grid(makeTileGrid(w, h, rs.tileSize)) {}

  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + x; }
  bool isAdaptive() const { return settings.aa == AaPattern::Adaptive; }
  int firstSamples() const { return std::min(settings.spp, kAdaptiveFirstSamples); }

  void aovs(int x, int y, RayCounts& counts) {
    tracePixelAovs(frame, geometry, image, x, y, counts);
  }

  /// Samples [a, b) of the pixels of `r` added to the previous sums, pixel-major as render()
  /// traces them.
  template <typename TraceAll>
  bool uniformTile(const TileRect& r, int a, int b, TraceAll&& traceAll, SampleList& list,
                   RayCounts& counts) {
    list.clear();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        for (int k = a; k < b; ++k) list.add(x, y, k);
    if (!traceAll(list)) return false;
    for (std::size_t i = 0; i < list.samples.size(); i += std::size_t(b - a)) {
      const std::size_t p = index(list.samples[i].x, list.samples[i].y);
      glm::vec3 s = a == 0 ? glm::vec3(0.0f) : sum[p];
      for (int k = 0; k < b - a; ++k) s += list.radiance[i + std::size_t(k)];
      nextSum[p] = s;
    }
    for (int y = r.y0; y < r.y1 && a == 0 && settings.aovs; ++y)
      for (int x = r.x0; x < r.x1; ++x) aovs(x, y, counts);
    return true;
  }

  /// The adaptive first pass over `r` (a tile of the region grown by its apron).
  template <typename TraceAll>
  bool adaptiveFirstTile(const TileRect& r, TraceAll&& traceAll, SampleList& list,
                         RayCounts& counts) {
    std::vector<FirstPass> block;
    if (!firstPass(r.x0, r.y0, r.x1, r.y1, firstSamples(), traceAll, list, block)) return false;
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

  /// Adds sample value c to pixel i's next sum and range.
  void addSample(std::size_t i, const glm::vec3& c) {
    AdaptivePixel& p = nextAdaptive[i];
    nextSum[i] += c;
    p.lo = glm::min(p.lo, c);
    p.hi = glm::max(p.hi, c);
    ++p.n;
  }

  /// Mitchell's refinement of the pixels of `r` continued up to sample index b, as adaptiveTile()
  /// does it: the probe samples of the undecided Probe pixels as one list, then (once their test
  /// has chosen) the samples of the Full pixels as another. Each pixel's in sample order.
  template <typename TraceAll>
  bool adaptiveTile(const TileRect& r, int b, TraceAll&& traceAll, SampleList& list) {
    const int probe = std::min(settings.spp, 2 * firstSamples());
    list.clear();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t i = index(x, y);
        AdaptivePixel p = adaptive[i];
        if (p.pending) {
          p.pending = false;
          p.refinement = firstSamples() < settings.spp
                             ? kdtrace::refinement(first, width, height, x, y, firstSamples(),
                                                   settings.aaThreshold)
                             : Refinement::None;
        }
        nextSum[i] = sum[i];
        nextAdaptive[i] = p;
        if (p.refinement != Refinement::Probe || p.decided) continue;
        for (int n = p.n; n < std::min(b, probe); ++n) list.add(x, y, n);
      }
    if (!traceAll(list)) return false;
    for (std::size_t k = 0; k < list.samples.size(); ++k) {
      const std::size_t i = index(list.samples[k].x, list.samples[k].y);
      addSample(i, list.radiance[k]);
      AdaptivePixel& p = nextAdaptive[i];
      if (p.n != probe) continue;
      p.decided = true;
      if (samplesDisagree(p.lo, p.hi, settings.aaThreshold)) p.refinement = Refinement::Full;
    }
    list.clear();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        const AdaptivePixel& p = nextAdaptive[index(x, y)];
        if (p.refinement != Refinement::Full) continue;
        for (int n = p.n; n < b; ++n) list.add(x, y, n);
      }
    if (!traceAll(list)) return false;
    for (std::size_t k = 0; k < list.samples.size(); ++k) {
      const std::size_t i = index(list.samples[k].x, list.samples[k].y);
      nextSum[i] += list.radiance[k];
      ++nextAdaptive[i].n;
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
  buffers.resize(std::size_t(threads));
  const std::function<bool()> stopping = cancelled;
  const bool complete = runPool(tileCount, threads, &stop, [&](int tile, int worker) {
    RayCounts counts;
    const TileRect& r = tiles[std::size_t(tile)];
    WorkerBuffers& mine = buffers[std::size_t(worker)];
    const auto traceAll = [&](SampleList& list) {
      return tracer.trace(list, counts, mine.tracer, stopping);
    };
    const bool ok = adaptiveFirst  ? adaptiveFirstTile(r, traceAll, mine.list, counts)
                    : isAdaptive() ? adaptiveTile(r, b, traceAll, mine.list)
                                   : uniformTile(r, a, b, traceAll, mine.list, counts);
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
    m.image.instanceId.assign(pixels, SurfaceHit::kNotInstanced);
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
