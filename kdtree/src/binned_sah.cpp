#include "binned_sah.h"

#include <algorithm>
#include <array>

#include "clip.h"

namespace kdt::detail {
namespace {

constexpr int kMaxBins = 256;

struct AxisBins {
  std::array<std::uint32_t, kMaxBins> starts{}, ends{};
};

}  // namespace

SplitChoice findBinnedSplit(const Ref* refs, std::size_t n, const Aabb& box, const Config& config) {
  SplitChoice best;
  const int bins = std::clamp(config.bins, 2, kMaxBins);
  const Vec3 e = box.extent();
  if (!(2.0 * (double(e.x) * e.y + double(e.y) * e.z + double(e.z) * e.x) > 0.0)) return best;
  float scale[3], lo[3];
  bool live[3];
  for (int a = 0; a < 3; ++a) {
    live[a] = box.hi[a] > box.lo[a];
    lo[a] = box.lo[a];
    scale[a] = live[a] ? float(bins) / (box.hi[a] - box.lo[a]) : 0.0f;
  }
  AxisBins count[3];
  const auto bin = [&](int a, float x) {
    // The clamp also catches the float product rounding up to `bins` at the box's top.
    return std::clamp(static_cast<int>((x - lo[a]) * scale[a]), 0, bins - 1);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      ++count[a].starts[bin(a, refs[i].box.lo[a])];
      ++count[a].ends[bin(a, refs[i].box.hi[a])];
    }
  for (int a = 0; a < 3; ++a) {
    if (!live[a]) continue;
    const AxisCost cost(config, box, a);
    const double width = (double(box.hi[a]) - box.lo[a]) / bins;
    // Plane j lies between bins j − 1 and j: N_L counts the starts below it, N_R the ends above.
    std::size_t nl = 0, nr = n;
    for (int j = 1; j < bins; ++j) {
      nl += count[a].starts[j - 1];
      nr -= count[a].ends[j - 1];
      const float p = static_cast<float>(box.lo[a] + width * j);
      if (!(p > box.lo[a] && p < box.hi[a])) continue;
      const double c = cost(p, nl, nr);
      if (!best.found || c < best.cost) best = {true, a, p, false, c, nl, nr};
    }
  }
  return best;
}

std::pair<std::size_t, std::size_t> partitionRefs(Ref* refs, std::size_t n,
                                                  const std::vector<Triangle>& tris,
                                                  const SplitChoice& s, const Aabb& leftBox,
                                                  const Aabb& rightBox, Ref* right) {
  const int a = s.axis;
  const float p = s.pos;
  std::size_t nl = 0, nr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Ref r = refs[i];
    const float lo = r.box.lo[a], hi = r.box.hi[a];
    if (lo == hi && lo == p) {
      if (s.planarLeft)
        refs[nl++] = r;
      else
        right[nr++] = r;
    } else if (hi <= p) {
      refs[nl++] = r;
    } else if (lo >= p) {
      right[nr++] = r;
    } else {
      const Aabb l = clipTriangleBounds(tris[r.tri], leftBox);
      const Aabb rr = clipTriangleBounds(tris[r.tri], rightBox);
      if (!l.empty()) refs[nl++] = {l, r.tri};
      if (!rr.empty()) right[nr++] = {rr, r.tri};
    }
  }
  return {nl, nr};
}

}  // namespace kdt::detail
