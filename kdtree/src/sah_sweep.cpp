#include "sah_sweep.h"

namespace kdt::detail {

SplitChoice findBestSplit(const EventList (&events)[3], const Aabb& box, std::size_t n,
                          const Config& config) {
  SplitChoice best;
  const Vec3 e = box.extent();
  if (!(2.0 * (double(e.x) * e.y + double(e.y) * e.z + double(e.z) * e.x) > 0.0)) return best;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box.hi[axis] > box.lo[axis])) continue;
    const AxisCost cost(config, box, axis);
    const float lo = box.lo[axis], hi = box.hi[axis];
    const EventList& list = events[axis];
    const std::size_t size = list.size();
    std::size_t nl = 0, nr = n;
    for (std::size_t i = 0; i < size;) {
      const float p = list[i].pos;
      std::size_t ends = 0, planars = 0, starts = 0;
      for (; i < size && list[i].pos == p && list[i].type() == EventType::End; ++i) ++ends;
      for (; i < size && list[i].pos == p && list[i].type() == EventType::Planar; ++i) ++planars;
      for (; i < size && list[i].pos == p && list[i].type() == EventType::Start; ++i) ++starts;
      nr -= planars + ends;
      if (p > lo && p < hi) {
        // The triangles in the plane are costed on each side and put on the cheaper (W&H §4.1).
        const double left = cost(p, nl + planars, nr);
        const double right = planars ? cost(p, nl, nr + planars) : left;
        const bool planarLeft = left <= right;
        const double c = planarLeft ? left : right;
        if (!best.found || c < best.cost) best = {true, axis, p, planarLeft, c};
      }
      nl += starts + planars;
    }
  }
  return best;
}

}  // namespace kdt::detail
