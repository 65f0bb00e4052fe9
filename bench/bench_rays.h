// The rays the kd-tree benchmark traces, generated once per scene so that every accelerator
// answers exactly the same queries.
#pragma once

#include <cstdint>
#include <vector>

#include "kdtree/geometry.h"

namespace kdtrace::bench {

using RayQuery = kdt::RayQuery;

/// One ray per pixel of a width × height pinhole camera (45° vertical field of view) on the +z
/// side of the box, looking at its centre from far enough to see all of it.
std::vector<RayQuery> primaryRays(const kdt::Aabb& box, int width, int height);

/// Origins uniform in the box, directions uniform on the unit sphere, t in [0, inf).
std::vector<RayQuery> randomRays(const kdt::Aabb& box, std::size_t count, std::uint32_t seed);

/// Segments between two points uniform in the box: org = a, dir = b − a, t in [0, 1].
std::vector<RayQuery> shadowRays(const kdt::Aabb& box, std::size_t count, std::uint32_t seed);

}  // namespace kdtrace::bench
