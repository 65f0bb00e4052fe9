// Spawning secondary rays without hitting their own surface and without a global epsilon.
//
// Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems
// (2019), ch. 6: the hit point is moved along the geometric normal by a fixed number of ulps of
// each coordinate (an integer offset on the float's bit pattern), so the offset grows with the
// coordinate's own rounding error. Near zero the ulps become too small to cover the error, which
// comes from the *other* coordinates of the triangle, and the paper falls back to a small absolute
// offset for |p| < 1/32. Their constants (1/32, 1/65536) assume a scene of size about one; here
// both are taken relative to the largest vertex coordinate of the hit triangle (`magnitude`), so
// the whole method is invariant under scaling the scene.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace kdtrace {

namespace ray_offset_detail {
inline constexpr float kOrigin = 1.0f / 32.0f;         // below this (relative) use the fallback
inline constexpr float kFloatScale = 1.0f / 65536.0f;  // fallback offset (relative)
inline constexpr float kIntScale = 256.0f;             // ulps per unit of normal component

inline float offsetComponent(float p, float n, float magnitude) {
  if (std::fabs(p) < kOrigin * magnitude) return p + kFloatScale * magnitude * n;
  const std::int32_t ulps = static_cast<std::int32_t>(kIntScale * n);
  const std::int32_t bits = std::bit_cast<std::int32_t>(p);
  return std::bit_cast<float>(bits + (p < 0.0f ? -ulps : ulps));
}
}  // namespace ray_offset_detail

/// Moves `p` off its surface to the side of `towards`: along the unit geometric normal `ng`, or
/// along -ng when `towards` points below the surface. `magnitude` is SurfaceHit::magnitude.
inline glm::vec3 offsetRayOrigin(glm::vec3 p, glm::vec3 ng, float magnitude, glm::vec3 towards) {
  const glm::vec3 n = glm::dot(ng, towards) < 0.0f ? -ng : ng;
  using ray_offset_detail::offsetComponent;
  return {offsetComponent(p.x, n.x, magnitude), offsetComponent(p.y, n.y, magnitude),
          offsetComponent(p.z, n.z, magnitude)};
}

/// Shadow rays end this fraction of the way to a point light, so that a surface at the light's
/// exact position does not count as a blocker. Relative, hence independent of scene scale.
inline constexpr float kShadowRayEnd = 1.0f - 1.0f / 65536.0f;

}  // namespace kdtrace
