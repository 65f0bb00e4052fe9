#include "sah_sweep.h"

namespace kdt::detail {
namespace {

/// Surface area of a box given as its three extents; double so that the cost ratios of thin
/// boxes do not lose their digits.
double area(double ex, double ey, double ez) {
  return 2.0 * (ex * ey + ey * ez + ez * ex);
}

struct AxisSweep {
  const Config& config;
  const Aabb& box;
  int axis;
  double invArea;
  SplitChoice& best;

  /// Wald & Havran eq. 3, C = λ·(K_T + K_I·(P_L·N_L + P_R·N_R)), with their λ = 1 − emptyBonus for
  /// a split with an empty side, here scaled by the fraction of the node's extent along the axis
  /// that the empty side takes: with W&H's constant λ every cut of an empty sliver, however thin,
  /// passes the termination test (a thin slab keeps most of the node's area), and the tree runs to
  /// its depth limit.
  double cost(double pl, double pr, std::size_t nl, std::size_t nr, double emptyFraction) const {
    const double c = config.traversalCost + config.intersectionCost * (pl * nl + pr * nr);
    return (nl == 0 || nr == 0) ? c * (1.0 - config.emptyBonus * emptyFraction) : c;
  }

  void candidate(float p, std::size_t nl, std::size_t np, std::size_t nr) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const double e1 = double(box.hi[a1]) - box.lo[a1], e2 = double(box.hi[a2]) - box.lo[a2];
    const double pl = area(double(p) - box.lo[axis], e1, e2) * invArea;
    const double pr = area(double(box.hi[axis]) - p, e1, e2) * invArea;
    const double extent = double(box.hi[axis]) - box.lo[axis];
    const double fl = (double(p) - box.lo[axis]) / extent, fr = (double(box.hi[axis]) - p) / extent;
    const double left = cost(pl, pr, nl + np, nr, nl + np == 0 ? fl : fr);
    const double right = cost(pl, pr, nl, nr + np, nl == 0 ? fl : fr);
    const bool planarLeft = left <= right;
    const double c = planarLeft ? left : right;
    if (!best.found || c < best.cost) best = {true, axis, p, planarLeft, c};
  }
};

}  // namespace

SplitChoice findBestSplit(const EventList (&events)[3], const Aabb& box, std::size_t n,
                          const Config& config) {
  SplitChoice best;
  const Vec3 e = box.extent();
  const double rootArea = area(e.x, e.y, e.z);
  if (!(rootArea > 0.0)) return best;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box.hi[axis] > box.lo[axis])) continue;
    AxisSweep sweep{config, box, axis, 1.0 / rootArea, best};
    const EventList& list = events[axis];
    std::size_t nl = 0, nr = n;
    for (std::size_t i = 0; i < list.size();) {
      const float p = list[i].pos;
      std::size_t ends = 0, planars = 0, starts = 0;
      for (; i < list.size() && list[i].pos == p && list[i].type() == EventType::End; ++i) ++ends;
      for (; i < list.size() && list[i].pos == p && list[i].type() == EventType::Planar; ++i)
        ++planars;
      for (; i < list.size() && list[i].pos == p && list[i].type() == EventType::Start; ++i)
        ++starts;
      nr -= planars + ends;
      if (p > box.lo[axis] && p < box.hi[axis]) sweep.candidate(p, nl, planars, nr);
      nl += starts + planars;
    }
  }
  return best;
}

}  // namespace kdt::detail
