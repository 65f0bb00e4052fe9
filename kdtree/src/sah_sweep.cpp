#include "sah_sweep.h"

namespace kdt::detail {

SplitChoice findBestSplit(const EventSpan (&events)[3], const Aabb& box, std::size_t n,
                          const Config& config) {
  SplitChoice best;
  const Vec3 e = box.extent();
  if (!(2.0 * (double(e.x) * e.y + double(e.y) * e.z + double(e.z) * e.x) > 0.0)) return best;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box.hi[axis] > box.lo[axis])) continue;
    const AxisCost cost(config, box, axis);
    // Positions compared as ordered keys: the same order as the floats, without decoding.
    const std::uint32_t lo = orderedBits(box.lo[axis]), hi = orderedBits(box.hi[axis]);
    const Event* list = events[axis].data;
    const std::size_t size = events[axis].size;
    std::size_t nl = 0, nr = n;
    for (std::size_t i = 0; i < size;) {
      const std::uint32_t p = list[i].posKey();
      // The counts of the end, planar and start events at p, 21 bits each of one register: an
      // array indexed by the type made each increment wait on the last through memory.
      constexpr unsigned kField = 21;
      constexpr std::uint64_t kMask = (std::uint64_t{1} << kField) - 1;
      std::uint64_t counts = 0;
      do {
        counts += std::uint64_t{1} << (((list[i].key >> 30) & 3u) * kField);
        ++i;
      } while (i < size && list[i].posKey() == p);
      const std::size_t ends = counts & kMask, planars = (counts >> kField) & kMask,
                        starts = counts >> (2 * kField);
      nr -= planars + ends;
      if (p > lo && p < hi) {
        // The triangles in the plane are costed on each side and put on the cheaper (W&H §4.1).
        const float pos = fromOrderedBits(p);
        const double left = cost(pos, nl + planars, nr);
        const double right = planars ? cost(pos, nl, nr + planars) : left;
        const bool planarLeft = left <= right;
        const double c = planarLeft ? left : right;
        if (!best.found || c < best.cost)
          best = {true,
                  axis,
                  pos,
                  planarLeft,
                  c,
                  planarLeft ? nl + planars : nl,
                  planarLeft ? nr : nr + planars};
      }
      nl += starts + planars;
    }
  }
  return best;
}

}  // namespace kdt::detail
