// The tracer asks closest-hit and any-hit questions through this interface and does not care
// which structure answers them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "kdtree/geometry.h"
#include "kdtree/triangle_intersect.h"

namespace kdtrace {

class Accelerator {
 public:
  virtual ~Accelerator() = default;
  /// Closest hit with t in [tMin, tMax]; Hit::prim is the index into the triangle list it was built
  /// on.
  virtual kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const = 0;
  /// Any hit with t in [tMin, tMax] (shadow rays stop at the first blocker).
  virtual bool occluded(const kdt::Ray& ray, float tMin, float tMax) const = 0;
  /// The same questions for many rays at once, answers[i] for queries[i], with the same answers.
  /// The kd-tree traces several rays in turn, which is faster on incoherent rays and slower on
  /// coherent ones (docs/kdtree.md); the default asks one ray at a time. The spans' sizes must
  /// match.
  virtual void intersectAll(std::span<const kdt::RayQuery> queries, std::span<kdt::Hit> hits) const;
  virtual void occludedAll(std::span<const kdt::RayQuery> queries,
                           std::span<std::uint8_t> occluded) const;
  virtual std::string name() const = 0;
  virtual double buildSeconds() const = 0;
  /// Named figures of the built structure, for `kdtrace info` and the viewer's panel.
  virtual std::vector<std::pair<std::string, std::string>> statistics() const = 0;
};

/// Embree: Intel's Embree 3 (robust mode, build quality HIGH), a yardstick for whole renders; only
/// where the build found it (acceleratorAvailable).
enum class AcceleratorKind { BruteForce, KdTree, Embree };

/// Whether this build can make the kind (Embree is optional).
bool acceleratorAvailable(AcceleratorKind kind);

struct AcceleratorOptions {
  AcceleratorKind kind = AcceleratorKind::KdTree;
  kdt::TriangleTest triangleTest = kdt::TriangleTest::Watertight;
  int threads = 0;  ///< build threads; 0 = all cores
  /// When set, makeAccelerator returns build(triangles) instead, whatever `kind`: renders through
  /// a caller's own Accelerator (the exact reference of tests/oracle, docs/exactness.md). It must
  /// not return null and must answer with ids into `triangles`. (Its initializer keeps
  /// designated initializers that leave it out free of -Wmissing-field-initializers.)
  std::function<std::unique_ptr<Accelerator>(std::vector<kdt::Triangle> triangles)> build = nullptr;
};

std::unique_ptr<Accelerator> makeAccelerator(std::vector<kdt::Triangle> triangles,
                                             const AcceleratorOptions& options = {});

}  // namespace kdtrace
