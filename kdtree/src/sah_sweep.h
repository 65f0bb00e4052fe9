// The linear-time SAH sweep over one node's sorted events (Wald & Havran 2006, Algorithm 4
// "FindPlane" with the planar counts of §4.1).
#pragma once

#include <cstddef>

#include "events.h"
#include "kdtree/kdtree.h"

namespace kdt::detail {

struct SplitChoice {
  bool found = false;  ///< false when the box has no plane strictly inside it
  int axis = 0;
  float pos = 0.0f;
  bool planarLeft = true;  ///< which side the triangles lying in the plane go to
  double cost = 0.0;       ///< expected cost, in the Config's units, of splitting here
};

/// The cheapest plane strictly inside `box` for the node's `n` triangles.
SplitChoice findBestSplit(const EventList (&events)[3], const Aabb& box, std::size_t n,
                          const Config& config);

}  // namespace kdt::detail
