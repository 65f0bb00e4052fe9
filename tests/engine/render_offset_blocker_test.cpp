// A secondary-ray offset must be large enough to leave its own surface and small enough to skip no
// real blocker: each component moves by at most |n_i|·dot(|n|, e) plus two ulps of itself, e being
// the hit point's error bound (engine/src/render/ray_offset.h; docs/exactness.md "Secondary-ray
// offsets from the hit's error bound"). Checked with thin occluders a few ulps above a receiver,
// and with a point light lying on a surface at the far end of the shadow ray.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "kdtrace/scene_geometry.h"
#include "render/ray_offset.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

float ulpOf(float x) {
  x = std::fabs(x);
  return std::nextafter(x, std::numeric_limits<float>::infinity()) - x;
}

/// Horizontal square [cx ± h] × [cz ± h] at height y (facing +y) as one quad.
void addSquare(Scene& scene, double cx, double y, double cz, double h, int material) {
  const float x0 = float(cx - h), x1 = float(cx + h), z0 = float(cz - h), z1 = float(cz + h);
  test::addQuad(scene, {x0, float(y), z0}, {x0, float(y), z1}, {x1, float(y), z1},
                {x1, float(y), z0}, material);
}

struct BlockerCase {
  float magnitude;  ///< of the receiver's x and z
  bool atHeight;    ///< receiver at y = magnitude (else at y = 0, where its y error is zero)
};

/// The receiver's hit near its centre, a thin occluder k ulps of the magnitude above it and a
/// point light 16 times as high: whether the shadow ray is blocked, and the offset it started at.
struct BlockerResult {
  bool blocked;
  double height, offset, bound;
};

BlockerResult shadowThroughOccluder(const BlockerCase& c, double k) {
  Scene scene = test::emptyScene();
  const int material = test::addMaterial(scene, test::blackMaterial());
  const double m = c.magnitude, y = c.atHeight ? m : 0.0;
  addSquare(scene, m, y, m, m * 1e-3, material);  // triangle 0: the receiver
  const SceneGeometry receiverOnly(scene, test::bruteForce(), Coordinates::World);
  const SurfaceHit hit = receiverOnly.surface(kdt::Hit{1.0f, 0.3f, 0.4f, 0});
  const double h = k * double(ulpOf(c.magnitude));
  const double yOccluder = double(float(double(hit.position.y) + h));
  const double height = yOccluder - double(hit.position.y);
  addSquare(scene, hit.position.x, yOccluder, hit.position.z, std::max(4.0 * h, m * 1e-4),
            material);
  const SceneGeometry geometry(scene, test::bruteForce(), Coordinates::World);
  const glm::vec3 light =
      hit.position + glm::vec3(0.3f, 1.0f, 0.2f) * float(16.0 * std::max(h, 1e-30));
  const glm::vec3 org = offsetRayOrigin(hit, light - hit.position);
  const ShadowSegment s = shadowSegmentTo(org, light);
  const double d = glm::dot(glm::abs(hit.geometricNormal), hit.pointError);
  const double bound = d + 2.0 * ulpOf(std::fabs(hit.position.y) + float(d));
  return {shadowSegmentBlocked(geometry, org, s, geometry.triangle(hit.prim)), height,
          double(org.y) - double(hit.position.y), bound};
}

/// k from 4 to 10⁶ ulps at magnitudes 1 … 10⁷: whenever the occluder is further than the offset
/// bound, it blocks; the offset itself stays within the bound (a few ulps of the receiver's y).
TEST(RayOffset, ThinOccluderBeyondTheReceiversErrorBoundAlwaysBlocks) {
  const double ks[] = {4, 5, 6, 8, 12, 16, 32, 64, 128, 256, 1024, 1e4, 1e5, 1e6};
  for (const bool atHeight : {true, false})
    for (float m = 1.0f; m <= 1e7f; m *= 10.0f) {
      const BlockerCase c{m, atHeight};
      double firstBlocked = -1;
      for (const double k : ks) {
        const BlockerResult r = shadowThroughOccluder(c, k);
        const std::string label = "magnitude " + std::to_string(m) + (atHeight ? " at y" : " y=0") +
                                  ", k " + std::to_string(k);
        EXPECT_GT(r.offset, 0.0) << label;
        EXPECT_LE(r.offset, r.bound) << label;
        if (r.height > r.bound) {
          EXPECT_TRUE(r.blocked) << label << ", height " << r.height;
        }
        if (r.blocked && firstBlocked < 0) firstBlocked = k;
      }
      std::printf("receiver at %s, magnitude %.0e: blocked from k = %g ulps\n",
                  atHeight ? "y = magnitude" : "y = 0", double(m), firstBlocked);
    }
}

/// A point light on a ceiling, seen from a floor below at angles from straight up to about 1.1°
/// above grazing: the ceiling never shadows it, at every magnitude; and a blocker parallel to the
/// ceiling 4 ulps of the light's coordinates (plus 32 u of the segment) below it still blocks.
TEST(RayOffset, PointLightLyingOnASurfaceIsNotShadowedByIt) {
  for (float m = 1.0f; m <= 1e7f; m *= 10.0f) {
    const double height = std::max(1.0, double(m) * 1e-3);
    Scene scene = test::emptyScene();
    const int material = test::addMaterial(scene, test::blackMaterial());
    addSquare(scene, m, 0.0, m, height * 100.0, material);         // floor, triangles 0 and 1
    addSquare(scene, m, m + height, m, height * 200.0, material);  // ceiling
    const SceneGeometry geometry(scene, test::bruteForce(), Coordinates::World);
    const glm::vec3 light(m, float(m + height), m);
    int unblocked = 0, rays = 0;
    for (const float u : {0.01f, 0.2f, 0.45f, 0.7f, 0.98f})
      for (const float v : {0.0f, 0.01f, 0.3f}) {
        if (u + v > 1.0f) continue;
        for (std::uint32_t prim : {0u, 1u}) {
          const SurfaceHit hit = geometry.surface(kdt::Hit{1.0f, u, v, prim});
          const glm::vec3 org = offsetRayOrigin(hit, light - hit.position);
          const ShadowSegment s = shadowSegmentTo(org, light);
          ++rays;
          const bool blocked = shadowSegmentBlocked(geometry, org, s, geometry.triangle(hit.prim));
          unblocked += !blocked;
          EXPECT_FALSE(blocked) << "magnitude " << m << ", receiver " << hit.position.x << " "
                                << hit.position.z << ", tMax " << s.tMax;
          Scene withBlocker = scene;
          // Below the segment's end by more than the triangle test's own t error there.
          const kdt::Ray ray{{org.x, org.y, org.z}, {s.dir.x, s.dir.y, s.dir.z}};
          double tError = 0.0;
          for (std::uint32_t ceiling : {2u, 3u})
            tError =
                std::max(tError, double(kdt::watertightErrorBounds(kdt::WatertightRay(ray),
                                                                   geometry.triangle(ceiling), 1.0f)
                                            .t));
          const double gap =
              std::fabs(s.dir.y) * (1.0 - s.tMax + 2.0 * tError) + 4.0 * ulpOf(m + float(height));
          addSquare(withBlocker, m, double(light.y) - gap, m, height * 200.0, material);
          const SceneGeometry blockerGeometry(withBlocker, test::bruteForce(), Coordinates::World);
          EXPECT_TRUE(shadowSegmentBlocked(blockerGeometry, org, s, geometry.triangle(hit.prim)))
              << "magnitude " << m << ", blocker " << gap << " below the light";
        }
      }
    std::printf("magnitude %.0e: %d of %d shadow rays to a light on the ceiling unblocked\n",
                double(m), unblocked, rays);
  }
}

}  // namespace
}  // namespace kdtrace
