// The order in which a generation's reflection and refraction rays reach the accelerator. A hit's
// rays are made side by side (a glass surface's reflection, then its refraction), so in hit order
// fours of them seldom move the same way along every axis and never form packets. Grouped by the
// octant of their direction, neighbouring pixels' rays off one mirror or one glass ball come
// together and do (kdtree/src/traversal_packet.h): on bench-bunny the secondary rays' closest-hit
// queries took 0.52–0.62× the time (docs/performance.md, "Wavefront integrator").
//
// Only the order of the queries changes: each one still gets the same answer, and each ray's link
// names where its radiance goes, so the image is the same bits.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kdtree/geometry.h"

namespace kdtrace {

/// Which of the eight octants `d` points into (a zero or NaN component counts as negative).
inline unsigned directionOctant(kdt::Vec3 d) {
  return static_cast<unsigned>(d.x > 0) | static_cast<unsigned>(d.y > 0) << 1 |
         static_cast<unsigned>(d.z > 0) << 2;
}

/// Writes `queries` and their `links` into `outQueries` and `outLinks` ordered by direction
/// octant, keeping the given order within an octant (a stable counting sort: O(n), no comparison).
template <typename Link>
void orderByOctant(const std::vector<kdt::RayQuery>& queries, const std::vector<Link>& links,
                   std::vector<kdt::RayQuery>& outQueries, std::vector<Link>& outLinks) {
  std::array<std::size_t, 9> start{};
  for (const kdt::RayQuery& q : queries) ++start[directionOctant(q.ray.dir) + 1];
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  outQueries.resize(queries.size());
  outLinks.resize(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const std::size_t at = start[directionOctant(queries[i].ray.dir)]++;
    outQueries[at] = queries[i];
    outLinks[at] = links[i];
  }
}

}  // namespace kdtrace
