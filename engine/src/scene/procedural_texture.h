// Textures the project makes itself, so that a scene can be textured without an image file.
#pragma once

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// A squares × squares checkerboard (linear colours a and b, a in the top-left corner) with
/// texelsPerSquare texels along each square's side, so that bilinear filtering softens only the
/// one-texel border of each square. Wrap: Repeat.
Texture makeCheckerTexture(int squares, int texelsPerSquare, glm::vec3 a, glm::vec3 b);

}  // namespace kdtrace
