#include "bench_rays.h"

#include <cmath>
#include <limits>
#include <random>

namespace kdtrace::bench {
namespace {

kdt::Vec3 uniformIn(const kdt::Aabb& box, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const kdt::Vec3 e = box.extent();
  return {box.lo.x + u(rng) * e.x, box.lo.y + u(rng) * e.y, box.lo.z + u(rng) * e.z};
}

kdt::Vec3 normalized(kdt::Vec3 v) {
  return v * (1.0f / std::sqrt(kdt::dot(v, v)));
}

}  // namespace

std::vector<RayQuery> primaryRays(const kdt::Aabb& box, int width, int height) {
  const kdt::Vec3 centre = (box.lo + box.hi) * 0.5f;
  const kdt::Vec3 e = box.extent();
  const float radius = 0.5f * std::sqrt(kdt::dot(e, e));
  const float tanHalf = std::tan(0.5f * 45.0f * 3.14159265f / 180.0f);
  const kdt::Vec3 eye = centre + kdt::Vec3{0.0f, 0.0f, 1.1f * radius / tanHalf};
  const float aspect = float(width) / float(height);
  std::vector<RayQuery> rays;
  rays.reserve(std::size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float sx = (2.0f * (x + 0.5f) / width - 1.0f) * tanHalf * aspect;
      const float sy = (1.0f - 2.0f * (y + 0.5f) / height) * tanHalf;
      rays.push_back(
          {{eye, normalized({sx, sy, -1.0f})}, 0.0f, std::numeric_limits<float>::infinity()});
    }
  return rays;
}

std::vector<RayQuery> randomRays(const kdt::Aabb& box, std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), phi(0.0f, 2.0f * 3.14159265f);
  std::vector<RayQuery> rays(count);
  for (RayQuery& q : rays) {
    // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform (Archimedes).
    const float z = u(rng), a = phi(rng), r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    q = {{uniformIn(box, rng), {r * std::cos(a), r * std::sin(a), z}},
         0.0f,
         std::numeric_limits<float>::infinity()};
  }
  return rays;
}

std::vector<RayQuery> shadowRays(const kdt::Aabb& box, std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<RayQuery> rays(count);
  for (RayQuery& q : rays) {
    const kdt::Vec3 a = uniformIn(box, rng), b = uniformIn(box, rng);
    q = {{a, b - a}, 0.0f, 1.0f};
  }
  return rays;
}

}  // namespace kdtrace::bench
