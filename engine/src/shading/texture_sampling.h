// Bilinear texture lookup with the glTF/OpenGL wrap modes, for Material's textures.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// Maps an integer texel index into [0, size) under `wrap` (OpenGL's REPEAT, CLAMP_TO_EDGE and
/// MIRRORED_REPEAT).
int wrapTexel(int i, int size, Texture::Wrap wrap);

/// Material's uv transforms: M · (u, v, 1). The identity returns uv unchanged, bit for bit.
inline glm::vec2 transformUv(const glm::mat3& m, glm::vec2 uv) {
  return glm::vec2(m * glm::vec3(uv, 1.0f));
}

/// Bilinear lookup at (u, v). Texel centres sit at ((i + 0.5) / width, 1 - (j + 0.5) / height):
/// row 0 is the top of the image, where v = 1 (Texture's convention). Non-finite uv give texel 0.
glm::vec3 sampleBilinear(const Texture& texture, glm::vec2 uv);

}  // namespace kdtrace
