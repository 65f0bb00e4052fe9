// The linear-time SAH sweep over one node's sorted events (Wald & Havran 2006, Algorithm 4
// "FindPlane" with the planar counts of §4.1), and the cost both it and the binned search use.
#pragma once

#include <cstddef>
#include <cstdint>

#include "events.h"
#include "kdtree/kdtree.h"

namespace kdt::detail {

struct SplitChoice {
  bool found = false;  ///< false when the box has no plane strictly inside it
  int axis = 0;
  float pos = 0.0f;
  bool planarLeft = true;  ///< which side the triangles lying in the plane go to
  double cost = 0.0;       ///< expected cost, in the Config's units, of splitting here
  /// The triangle counts the cost was computed with (the exact sweep's are exact: N_L = 0 means
  /// every triangle is right of the plane, and no triangle straddles it).
  std::size_t nl = 0, nr = 0;
};

/// Wald & Havran eq. 3, C = λ·(K_T + K_I·(P_L·N_L + P_R·N_R)), for planes on one axis of a box,
/// in double so that the area ratios of thin boxes keep their digits. λ = 1 − emptyBonus·f for a
/// split with an empty side, where f is the fraction of the node's extent along the axis that the
/// empty side takes: with W&H's constant λ every cut of an empty sliver, however thin, passes the
/// termination test (a thin slab keeps most of the node's area), and the tree runs to its depth
/// limit.
class AxisCost {
 public:
  AxisCost(const Config& config, const Aabb& box, int axis)
      : kt_(config.traversalCost), ki_(config.intersectionCost), bonus_(config.emptyBonus) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const double e1 = double(box.hi[a1]) - box.lo[a1], e2 = double(box.hi[a2]) - box.lo[a2];
    const double e0 = double(box.hi[axis]) - box.lo[axis];
    const double invArea = 1.0 / (2.0 * (e0 * e1 + e1 * e2 + e2 * e0));
    // P(x) = (2·e1·e2 + 2·x·(e1 + e2)) / area for a slab of thickness x.
    cap_ = 2.0 * e1 * e2 * invArea;
    side_ = 2.0 * (e1 + e2) * invArea;
    lo_ = box.lo[axis];
    hi_ = box.hi[axis];
    invExtent_ = 1.0 / e0;
  }

  double operator()(float p, std::size_t nl, std::size_t nr) const {
    const double xl = double(p) - lo_, xr = hi_ - double(p);
    const double pl = cap_ + side_ * xl, pr = cap_ + side_ * xr;
    // Through a signed integer: one instruction, where an unsigned 64-bit one takes a branch.
    const double dl = double(static_cast<std::int64_t>(nl)),
                 dr = double(static_cast<std::int64_t>(nr));
    const double c = kt_ + ki_ * (pl * dl + pr * dr);
    if (nl != 0 && nr != 0) return c;
    const double emptyFraction = (nl == 0 ? xl : xr) * invExtent_;
    return c * (1.0 - bonus_ * emptyFraction);
  }

 private:
  double kt_, ki_, bonus_;
  double cap_ = 0, side_ = 0, lo_ = 0, hi_ = 0, invExtent_ = 0;
};

/// The cheapest plane strictly inside `box` for the node's `n` triangles.
SplitChoice findBestSplit(const EventSpan (&events)[3], const Aabb& box, std::size_t n,
                          const Config& config);

}  // namespace kdt::detail
