#include "render/adaptive.h"

namespace kdtrace {

bool samplesDisagree(const glm::vec3& lo, const glm::vec3& hi, float threshold) {
  constexpr float kFloor = 1e-3f;
  for (int c = 0; c < 3; ++c)
    if (hi[c] - lo[c] > threshold * (hi[c] + lo[c] + kFloor)) return true;
  return false;
}

Refinement refinement(const std::vector<FirstPass>& block, int cols, int rows, int cx, int cy,
                      int firstSamples, float threshold) {
  const FirstPass& self = block[std::size_t(cy) * cols + cx];
  if (samplesDisagree(self.lo, self.hi, threshold)) return Refinement::Full;
  const glm::vec3 mean = self.sum / float(firstSamples);
  const int offsets[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (const auto& o : offsets) {
    const int x = cx + o[0], y = cy + o[1];
    if (x < 0 || y < 0 || x >= cols || y >= rows) continue;
    const glm::vec3 other = block[std::size_t(y) * cols + x].sum / float(firstSamples);
    if (samplesDisagree(glm::min(mean, other), glm::max(mean, other), threshold))
      return Refinement::Probe;
  }
  return Refinement::None;
}

}  // namespace kdtrace
