#include "pixel_difference.h"

#include <algorithm>
#include <cstdlib>

namespace kdtrace::ui {

std::string PixelDifference::text() const {
  return "mean |a - b| " + std::to_string(meanAbs) + "/255, " +
         std::to_string(100.0 * fractionOver) + "% of pixels off by > 3/255, largest " +
         std::to_string(largest) + "/255";
}

PixelDifference pixelDifference(const std::vector<std::uint32_t>& a,
                                const std::vector<std::uint32_t>& b) {
  PixelDifference d;
  if (a.size() != b.size() || a.empty()) {
    d.meanAbs = d.fractionOver = 1.0;
    d.largest = 255;
    return d;
  }
  std::size_t over = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(int((a[i] >> (8 * c)) & 0xFFu) - int((b[i] >> (8 * c)) & 0xFFu));
      d.meanAbs += e;
      worst = std::max(worst, e);
    }
    over += worst > 3;
    d.largest = std::max(d.largest, worst);
  }
  d.meanAbs /= 3.0 * double(a.size());
  d.fractionOver = double(over) / double(a.size());
  return d;
}

}  // namespace kdtrace::ui
