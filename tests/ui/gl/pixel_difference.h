// How far apart two packed RGBA8 images of one size are, for the GL tests' comparisons.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kdtrace::ui {

struct PixelDifference {
  double meanAbs = 0.0;       ///< per channel, in 1/255
  double fractionOver = 0.0;  ///< of the pixels, those with a channel off by more than 3/255
  int largest = 0;            ///< in 1/255
  std::string text() const;
};

PixelDifference pixelDifference(const std::vector<std::uint32_t>& a,
                                const std::vector<std::uint32_t>& b);

}  // namespace kdtrace::ui
