// The rays of one pixel, shared by the one-shot renderer (render.cpp) and the progressive one
// (progressive.cpp), so that both trace exactly the same samples and AOVs.
#pragma once

#include <cstddef>
#include <limits>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render/camera_rays.h"
#include "render/sampler.h"
#include "render/whitted.h"

namespace kdtrace {

/// The camera ray of sample s of pixel (x, y): its position from (seed, pixel, s) alone
/// (docs/sampling.md).
inline kdt::Ray pixelSampleRay(const RenderSettings& settings, const CameraFrame& frame, int x,
                               int y, int s) {
  glm::vec2 o = pixelSample(settings.aa, settings.spp, settings.seed, x, y, s);
  if (settings.filter == PixelFilter::Tent) o = tentWarp(o);
  return cameraRay(frame, float(x) + o.x, float(y) + o.y);
}

/// Sample s of pixel (x, y) traced depth first.
inline glm::vec3 tracePixelSample(const RenderSettings& settings, const CameraFrame& frame,
                                  const WhittedIntegrator& integrator, int x, int y, int s,
                                  RayCounts& counts) {
  ++counts.primary;
  return integrator.trace(pixelSampleRay(settings, frame, x, y, s), 0, counts);
}

/// Depth, triangle and instance ids and shading normal of the pixel-centre ray, into `image`.
inline void tracePixelAovs(const CameraFrame& frame, const SceneGeometry& geometry, Image& image,
                           int x, int y, RayCounts& counts) {
  const std::size_t i = std::size_t(y) * std::size_t(image.width) + x;
  ++counts.primary;
  const kdt::Ray ray = cameraRay(frame, float(x) + 0.5f, float(y) + 0.5f);
  const kdt::Hit hit =
      geometry.accelerator().intersect(ray, 0.0f, std::numeric_limits<float>::infinity());
  image.depth[i] = hit.t;
  image.primId[i] = hit.prim;
  image.normal[i] = glm::vec3(0.0f);
  image.instanceId[i] = SurfaceHit::kNotInstanced;
  if (!hit.valid()) return;
  const SurfaceHit surface = geometry.surface(hit);
  image.normal[i] = surface.shadingNormal;
  image.instanceId[i] = surface.instance;
}

}  // namespace kdtrace
