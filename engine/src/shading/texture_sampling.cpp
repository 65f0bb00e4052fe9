#include "shading/texture_sampling.h"

#include <cmath>

namespace kdtrace {

int wrapTexel(int i, int size, Texture::Wrap wrap) {
  switch (wrap) {
    case Texture::Wrap::ClampToEdge:
      return i < 0 ? 0 : (i >= size ? size - 1 : i);
    case Texture::Wrap::MirroredRepeat: {
      const int period = 2 * size;
      const int m = ((i % period) + period) % period;
      return m < size ? m : period - 1 - m;
    }
    case Texture::Wrap::Repeat:
      break;
  }
  return ((i % size) + size) % size;
}

namespace {

/// Splits a continuous texel coordinate into the lower texel index and the weight of the upper.
/// The coordinate is first reduced to a bounded range so that huge uv values cannot overflow int;
/// the reduction keeps the lookup exact for Repeat and MirroredRepeat (whole periods) and for
/// ClampToEdge (anything beyond the edge clamps the same).
void split(float coord, int size, int& i0, float& frac) {
  const double period = 2.0 * size;
  double c = coord;
  if (!std::isfinite(c)) c = 0.0;
  if (std::fabs(c) > 4.0 * period) c = std::fmod(c, period) + (c < 0 ? -period : period);
  const double f = std::floor(c);
  i0 = int(f);
  frac = float(c - f);
}

}  // namespace

glm::vec3 sampleBilinear(const Texture& tex, glm::vec2 uv) {
  if (tex.width <= 0 || tex.height <= 0) return glm::vec3(1.0f);
  int x0, y0;
  float fx, fy;
  split(uv.x * float(tex.width) - 0.5f, tex.width, x0, fx);
  split((1.0f - uv.y) * float(tex.height) - 0.5f, tex.height, y0, fy);
  const int xa = wrapTexel(x0, tex.width, tex.wrapS), xb = wrapTexel(x0 + 1, tex.width, tex.wrapS);
  const int ya = wrapTexel(y0, tex.height, tex.wrapT),
            yb = wrapTexel(y0 + 1, tex.height, tex.wrapT);
  auto texel = [&](int x, int y) { return tex.texels[std::size_t(y) * tex.width + x]; };
  const glm::vec3 top = glm::mix(texel(xa, ya), texel(xb, ya), fx);
  const glm::vec3 bottom = glm::mix(texel(xa, yb), texel(xb, yb), fx);
  return glm::mix(top, bottom, fy);
}

}  // namespace kdtrace
