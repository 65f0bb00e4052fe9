// The primary samples of a render traced in batches by the integrator RenderSettings::integrator
// names, shared by the one-shot renderer (render.cpp) and the progressive one (progressive.cpp) so
// that both trace the same samples the same way. Each sample's radiance is the same float whichever
// integrator traces it; the callers add a pixel's samples in sample order.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render/camera_rays.h"
#include "render/wavefront.h"
#include "render/whitted.h"

namespace kdtrace {

/// Sample s of pixel (x, y).
struct PixelSample {
  int x = 0, y = 0, s = 0;
};

/// Samples to trace and, once traced, their radiance (radiance[i] for samples[i]). Callers keep one
/// per thread and clear it, so that its storage is reused.
struct SampleList {
  std::vector<PixelSample> samples;
  std::vector<glm::vec3> radiance;
  void clear() { samples.clear(); }
  void add(int x, int y, int s) { samples.push_back({x, y, s}); }
};

/// A thread's buffers for SampleTracer.
struct SampleBuffers {
  std::vector<kdt::Ray> rays;
  WavefrontBuffers wavefront;
};

class SampleTracer {
 public:
  /// Keeps references; all must outlive the tracer.
  SampleTracer(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings,
               const CameraFrame& frame);

  /// Fills list.radiance for list.samples, in batches of at most kBatch primary rays; counts every
  /// ray. Returns false when `cancelled()` (asked between batches) is true: list.radiance is then
  /// incomplete.
  bool trace(SampleList& list, RayCounts& counts, SampleBuffers& buffers,
             const std::function<bool()>& cancelled) const;

  /// Primary rays per wavefront batch: a multiple of 4, so that a pixel's four samples or four
  /// neighbouring pixels' stay one packet.
  static constexpr std::size_t kBatch = 4096;

 private:
  const RenderSettings& settings_;
  const CameraFrame& frame_;
  WhittedIntegrator recursive_;
  WavefrontIntegrator wavefront_;
};

}  // namespace kdtrace
