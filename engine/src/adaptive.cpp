#include "adaptive.h"

namespace kdtrace {

bool samplesDisagree(const glm::vec3& lo, const glm::vec3& hi, float threshold) {
  constexpr float kFloor = 1e-3f;
  for (int c = 0; c < 3; ++c)
    if (hi[c] - lo[c] > threshold * (hi[c] + lo[c] + kFloor)) return true;
  return false;
}

}  // namespace kdtrace
