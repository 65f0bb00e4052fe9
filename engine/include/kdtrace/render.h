// The tile renderer: primary rays with supersampling, traced by the Whitted integrator on a pool
// of threads. Every sample's random numbers derive from (seed, pixel, sample index) alone, so an
// image is bit-identical whatever the thread count or tile order.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"

namespace kdtrace {

/// Grid: stratum centres; Jitter: one uniform point per stratum; Random: uniform; LowDiscrepancy:
/// Owen-scrambled Sobol points; Adaptive: 4 Sobol points, then up to spp where they or a
/// neighbour's disagree (Mitchell 1987; docs/sampling.md). New patterns go at the end: the viewer's
/// combo indexes this enum.
enum class AaPattern { Grid, Jitter, Random, LowDiscrepancy, Adaptive };

/// Pixel reconstruction filter. Tent (radius one pixel) is applied by filter importance sampling
/// (Ernst et al. 2006): sample positions are warped to the tent's density and averaged with equal
/// weights, so pixels stay independent of each other (and of threads).
enum class PixelFilter { Box, Tent };

/// How a tile's rays are traced: Wavefront, generation by generation through the accelerator's
/// batch queries (render/wavefront.h); Recursive, depth first one ray at a time (render/whitted.h).
/// Both give the same image, bit for bit, and the same ray counts.
enum class Integrator { Wavefront, Recursive };

struct TileRect {
  int x0, y0, x1, y1;  ///< half-open pixel rectangle
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// The deepest reflection/refraction recursion render() accepts.
inline constexpr int kMaxRecursionDepth = 64;

struct RenderSettings {
  int width = 0;   ///< 0: the camera's
  int height = 0;  ///< 0: the camera's
  int spp = 1;     ///< primary samples per pixel (one sample is the pixel centre, any pattern)
  AaPattern aa = AaPattern::Jitter;
  /// Adaptive only: a pixel whose first samples differ in any channel by a Mitchell contrast
  /// (max − min) / (max + min) above this gets the full spp (docs/sampling.md; its effect on
  /// scenes/edges.json is measured in docs/performance.md).
  float aaThreshold = 0.05f;
  PixelFilter filter = PixelFilter::Box;
  int maxDepth = 5;  ///< recursion depth of reflection/refraction rays (0: primary rays only)
  int threads = 0;   ///< 0: all hardware threads
  std::uint64_t seed = 0;
  int tileSize = 32;
  /// Also fill Image::depth, normal, primId and instanceId (one more primary ray per pixel).
  bool aovs = false;
  /// Empty: the whole image. Otherwise only the tiles meeting this rectangle are rendered (clipped
  /// to it) and every pixel outside stays 0: one work unit of a render farm (docs/cluster.md).
  TileRect crop{0, 0, 0, 0};
  /// Reflection and refraction rays whose path weight (the product of the k_r / k_t along the
  /// path) is below this in every channel are not traced: faster, and no longer exact. In [0, 1];
  /// 0 traces every ray that can change the image.
  float minWeight = 0.0f;
  /// false: also trace the rays whose contribution is exactly zero (shadow rays of a light that
  /// adds nothing, secondary rays of path weight zero). The image is the same either way; the
  /// comparison is what shows it.
  bool skipZeroContribution = true;
  Integrator integrator = Integrator::Wavefront;
};

/// Rays the integrator decided not to trace: those whose contribution is exactly zero, and with
/// RenderSettings::minWeight those whose path weight is below it. What a skipped ray would have
/// spawned is neither traced nor counted.
struct SkippedRays {
  std::uint64_t shadow = 0, reflection = 0, refraction = 0;
  std::uint64_t total() const { return shadow + reflection + refraction; }
};

struct RayCounts {
  std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0;
  SkippedRays skipped;  ///< not in total(): these were not traced
  std::uint64_t total() const { return primary + shadow + reflection + refraction; }
  RayCounts& operator+=(const RayCounts& o) {
    primary += o.primary;
    shadow += o.shadow;
    reflection += o.reflection;
    refraction += o.refraction;
    skipped.shadow += o.skipped.shadow;
    skipped.reflection += o.skipped.reflection;
    skipped.refraction += o.skipped.refraction;
    return *this;
  }
};

/// Linear float RGB, row 0 at the top. The AOVs are empty unless RenderSettings::aovs.
struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec3> rgb;
  std::vector<float> depth;       ///< camera-ray t of the first hit (+inf on a miss), pixel centre
  std::vector<glm::vec3> normal;  ///< shading normal of the first hit (0 on a miss)
  std::vector<std::uint32_t>
      primId;  ///< global triangle id of the first hit (kdt::kNoHit on a miss)
  /// Scene::instances index of the first hit (SurfaceHit::kNotInstanced on a miss or where the
  /// hit mesh is not instanced).
  std::vector<std::uint32_t> instanceId;

  glm::vec3& at(int x, int y) { return rgb[std::size_t(y) * width + x]; }
  const glm::vec3& at(int x, int y) const { return rgb[std::size_t(y) * width + x]; }
};

/// Optional hooks; the callbacks run on worker threads and must be thread-safe.
struct RenderControl {
  const std::atomic<bool>* cancel = nullptr;  ///< polled between tiles (and rows)
  std::function<void(const TileRect&)> tileDone;
  std::function<void(int tilesDone, int tilesTotal, std::uint64_t raysSoFar)> progress;
  /// Optional: render() sizes *target (width, height, rgb) before the first tile and writes every
  /// pixel there as it finishes, so that tileDone may read a finished tile while the others are
  /// still running (the viewer shows tiles as they complete). RenderResult::image holds the same
  /// pixels at the end.
  Image* target = nullptr;
};

struct RenderResult {
  Image image;
  RayCounts rays;
  double seconds = 0.0;
  bool cancelled = false;
};

/// Throws InputError for absurd settings (0×0 image, spp < 1, negative depth, ...).
RenderResult render(const Scene& scene, const SceneGeometry& geometry,
                    const RenderSettings& settings, const RenderControl& control = {});

}  // namespace kdtrace
