// Compiled with -ffp-contract=off (engine/CMakeLists.txt): a fused multiply-add would change the
// placements' last bits from one platform to the next.
#include "scene/scatter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kdtrace {
namespace {

/// splitmix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA
/// 2014; the constants of Vigna's reference code).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1): the top 53 bits as a binary fraction, exact in a double.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

glm::dvec3 triangleCross(const ScatterSurface& s, std::size_t t) {
  return glm::cross(s.corner(t, 1) - s.corner(t, 0), s.corner(t, 2) - s.corner(t, 0));
}

/// A unit vector (cos θ, sin θ) with θ uniform: a point uniform in the unit disc (by rejection from
/// the square) pushed out to the circle. 64 rejections in a row (odds 0.215^64) give θ = 0.
glm::dvec2 randomDirection(SplitMix64& rng) {
  for (int k = 0; k < 64; ++k) {
    const double x = 2.0 * rng.uniform() - 1.0, z = 2.0 * rng.uniform() - 1.0;
    const double r2 = x * x + z * z;
    if (r2 > 0.0 && r2 <= 1.0) {
      const double r = std::sqrt(r2);
      return {x / r, z / r};
    }
  }
  return {1.0, 0.0};
}

/// T(p) · R_y · S(s), R_y taking +X to (c, 0, −s') for direction (c, s').
glm::mat4 placement(const glm::dvec3& p, const glm::dvec2& dir, double s) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(float(dir.x * s), 0.0f, float(-dir.y * s), 0.0f);
  m[1] = glm::vec4(0.0f, float(s), 0.0f, 0.0f);
  m[2] = glm::vec4(float(dir.y * s), 0.0f, float(dir.x * s), 0.0f);
  m[3] = glm::vec4(float(p.x), float(p.y), float(p.z), 1.0f);
  return m;
}

}  // namespace

void ScatterSurface::add(const Mesh& mesh, const glm::mat4& toWorld) {
  const glm::dmat4 m(toWorld);
  corners_.reserve(corners_.size() + 3 * mesh.triangles.size());
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p(mesh.positions[t[k]]);
      corners_.push_back(glm::dvec3(m[0]) * p.x + glm::dvec3(m[1]) * p.y + glm::dvec3(m[2]) * p.z +
                         glm::dvec3(m[3]));
    }
}

double portableCosDegrees(double degrees) {
  const double x = std::clamp(degrees, 0.0, 180.0) * (3.141592653589793 / 180.0);
  // Terms x^2k / (2k)! fall below 1e-30 of the sum by k = 30 for x ≤ π.
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 30; ++k) {
    term *= -(x * x) / double((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sum;
}

std::vector<glm::mat4> scatterOnSurface(const ScatterSurface& surface,
                                        const ScatterSettings& settings) {
  // Cumulative area, so that a uniform number picks a triangle with probability ∝ its area.
  std::vector<double> cumulative(surface.triangleCount());
  double total = 0.0;
  for (std::size_t t = 0; t < cumulative.size(); ++t)
    cumulative[t] = total += 0.5 * glm::length(triangleCross(surface, t));
  std::vector<glm::mat4> out;
  const double minCos = settings.maxSlopeDegrees ? portableCosDegrees(*settings.maxSlopeDegrees)
                                                 : -std::numeric_limits<double>::infinity();
  // Nothing level enough: give up now rather than after count × attemptsPerPlacement attempts.
  bool anyLevel = !settings.maxSlopeDegrees;
  for (std::size_t t = 0; t < cumulative.size() && !anyLevel; ++t) {
    const glm::dvec3 n = triangleCross(surface, t);
    anyLevel = glm::length(n) > 0.0 && n.y / glm::length(n) >= minCos;
  }
  if (!(total > 0.0) || !anyLevel) return out;
  out.reserve(settings.count);
  SplitMix64 rng(settings.seed);
  const std::size_t attempts = settings.count * settings.attemptsPerPlacement;
  for (std::size_t k = 0; k < attempts && out.size() < settings.count; ++k) {
    // Each attempt draws, in this order: the triangle; then, unless its slope rejects it, the
    // point's two barycentric numbers, the rotation's pairs (with rotate) and the scale.
    const double target = rng.uniform() * total;
    const std::size_t t = std::min<std::size_t>(
        std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), target) -
                    cumulative.begin()),
        cumulative.size() - 1);
    if (settings.maxSlopeDegrees) {
      const glm::dvec3 n = triangleCross(surface, t);
      if (!(n.y / glm::length(n) >= minCos)) continue;
    }
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1.0) {  // the square's far half, folded back onto the triangle
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const glm::dvec3 a = surface.corner(t, 0);
    const glm::dvec3 p = a + u * (surface.corner(t, 1) - a) + v * (surface.corner(t, 2) - a);
    const glm::dvec2 dir = settings.rotate ? randomDirection(rng) : glm::dvec2(1.0, 0.0);
    const double s = settings.scaleLo + (settings.scaleHi - settings.scaleLo) * rng.uniform();
    out.push_back(placement(p, dir, s));
  }
  return out;
}

}  // namespace kdtrace
