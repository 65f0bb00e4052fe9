#include "scene/procedural_texture.h"

#include <string>

namespace kdtrace {

Texture makeCheckerTexture(int squares, int texelsPerSquare, glm::vec3 a, glm::vec3 b) {
  Texture t;
  t.name = "checker " + std::to_string(squares);
  t.width = t.height = squares * texelsPerSquare;
  t.texels.resize(std::size_t(t.width) * std::size_t(t.height));
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x)
      t.texels[std::size_t(y) * std::size_t(t.width) + x] =
          ((x / texelsPerSquare + y / texelsPerSquare) % 2 == 0) ? a : b;
  return t;
}

}  // namespace kdtrace
