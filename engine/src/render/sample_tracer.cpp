#include "render/sample_tracer.h"

#include <algorithm>

#include "render/pixel_rays.h"

namespace kdtrace {

SampleTracer::SampleTracer(const Scene& scene, const SceneGeometry& geometry,
                           const RenderSettings& settings, const CameraFrame& frame)
    : settings_(settings),
      frame_(frame),
      recursive_(scene, geometry, settings.maxDepth,
                 {settings.skipZeroContribution, settings.minWeight}),
      wavefront_(scene, geometry, settings.maxDepth,
                 {settings.skipZeroContribution, settings.minWeight}) {}

bool SampleTracer::trace(SampleList& list, RayCounts& counts, SampleBuffers& buffers,
                         const std::function<bool()>& cancelled) const {
  const std::size_t n = list.samples.size();
  list.radiance.resize(n);
  for (std::size_t begin = 0; begin < n; begin += kBatch) {
    if (cancelled()) return false;
    const std::size_t end = std::min(n, begin + kBatch);
    if (settings_.integrator == Integrator::Recursive) {
      for (std::size_t i = begin; i < end; ++i) {
        const PixelSample& p = list.samples[i];
        list.radiance[i] = tracePixelSample(settings_, frame_, recursive_, p.x, p.y, p.s, counts);
      }
      continue;
    }
    buffers.rays.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const PixelSample& p = list.samples[i];
      buffers.rays.push_back(pixelSampleRay(settings_, frame_, p.x, p.y, p.s));
    }
    counts.primary += end - begin;
    wavefront_.trace(buffers.rays, std::span(list.radiance).subspan(begin, end - begin), counts,
                     buffers.wavefront);
  }
  return true;
}

}  // namespace kdtrace
