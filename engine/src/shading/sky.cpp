#include "shading/sky.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shading/texture_sampling.h"

namespace kdtrace {

int cubeFace(glm::vec3 d, glm::vec2& st) {
  const glm::vec3 a = glm::abs(d);
  int face;
  float sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x >= 0.0f ? 0 : 1;
    sc = d.x >= 0.0f ? -d.z : d.z;
    tc = -d.y;
    ma = a.x;
  } else if (a.y >= a.z) {
    face = d.y >= 0.0f ? 2 : 3;
    sc = d.x;
    tc = d.y >= 0.0f ? d.z : -d.z;
    ma = a.y;
  } else {
    face = d.z >= 0.0f ? 4 : 5;
    sc = d.z >= 0.0f ? d.x : -d.x;
    tc = -d.y;
    ma = a.z;
  }
  st = {0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f)};
  return face;
}

glm::vec2 equirectUv(glm::vec3 d) {
  const float pi = std::numbers::pi_v<float>;
  return {0.5f + std::atan2(d.x, -d.z) / (2.0f * pi),
          0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / pi};
}

namespace {

/// Gradient from the horizon to the zenith (above) or to the ground (below), the square root
/// widening the bright band near the horizon as in a real clear sky; plus the sun disc.
glm::vec3 proceduralSky(const Sky& sky, glm::vec3 d) {
  const float y = std::clamp(d.y, -1.0f, 1.0f);
  glm::vec3 c = y >= 0.0f ? glm::mix(sky.horizon, sky.zenith, std::sqrt(y))
                          : glm::mix(sky.horizon, sky.ground, std::sqrt(-y));
  const float cosSun = glm::dot(d, sky.sunDirection);
  if (cosSun >= std::cos(glm::radians(sky.sunAngularRadius))) c += sky.sunColour;
  return c;
}

}  // namespace

glm::vec3 skyRadiance(const Sky& sky, glm::vec3 background, glm::vec3 dir) {
  switch (sky.type) {
    case Sky::Type::Cube: {
      glm::vec2 st;
      const int face = cubeFace(sky.leftHanded ? glm::vec3(dir.x, dir.y, -dir.z) : dir, st);
      // Row 0 is t = 0; Texture puts v = 1 at row 0.
      return sampleBilinear(sky.images[std::size_t(face)], {st.x, 1.0f - st.y});
    }
    case Sky::Type::Equirect:
      return sampleBilinear(sky.images[0], equirectUv(dir));
    case Sky::Type::Procedural:
      return proceduralSky(sky, dir);
    case Sky::Type::None:
      break;
  }
  return background;
}

}  // namespace kdtrace
