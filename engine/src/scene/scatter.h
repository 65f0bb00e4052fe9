// Random placements on a surface for a JSON scene's "scatter" objects (docs/scene-format.md,
// "scatter"). The placements are a function of the surface's triangles and the settings alone, the
// same on every platform: a generator of our own (splitmix64), doubles made from its integer bits,
// only IEEE-exact operations (+, −, ×, ÷, sqrt; no sin, cos or std:: distributions), and
// scatter.cpp is compiled without floating-point contraction (no FMA).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

struct ScatterSettings {
  std::size_t count = 1;
  std::uint64_t seed = 1;
  bool rotate = false;  ///< a random rotation about +Y
  double scaleLo = 1.0, scaleHi = 1.0;
  /// Points whose triangle's geometric normal is more than this from +Y are rejected.
  std::optional<double> maxSlopeDegrees;
  /// Attempts per requested placement before giving up (slope rejections use attempts).
  std::size_t attemptsPerPlacement = 100;
};

/// The world-space triangles placements are drawn on, in double.
class ScatterSurface {
 public:
  /// Adds `mesh`'s triangles with `toWorld` applied (affine: its last row is ignored).
  void add(const Mesh& mesh, const glm::mat4& toWorld);
  std::size_t triangleCount() const { return corners_.size() / 3; }
  const glm::dvec3& corner(std::size_t triangle, int k) const { return corners_[3 * triangle + k]; }

 private:
  std::vector<glm::dvec3> corners_;
};

/// Up to `settings.count` placements T(p) · R_y · S(s): p uniform over the surface's area, R_y a
/// uniform rotation about +Y (identity without `rotate`), s uniform in [scaleLo, scaleHi]. Fewer
/// come back only when max_slope rejected too many attempts (count × attemptsPerPlacement in all),
/// when no triangle is within max_slope (none), or when the surface has no area (none).
std::vector<glm::mat4> scatterOnSurface(const ScatterSurface& surface,
                                        const ScatterSettings& settings);

/// cos(degrees) from its Taylor series in double: the same bits on every platform, unlike libm's.
double portableCosDegrees(double degrees);

}  // namespace kdtrace
