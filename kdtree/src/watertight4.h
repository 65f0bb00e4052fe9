// The watertight test of triangle_intersect.h on four triangles at once, one per SIMD lane (GCC
// and Clang vector extensions, so it compiles to SSE, NEON or scalar code alike). Each lane does
// the scalar test's operations in the same order on the same floats, so t, u and v are the same
// bits as one scalar test would give; where the scalar test would take another path (an edge
// function exactly zero, a subnormal det or z-distance, a ray whose shear underflows), the four
// go through the scalar test instead. The gain is fewer unpredictable branches: on
// incoherent rays whether a ray passes a triangle is a coin toss, one misprediction per triangle
// for the scalar test, one per four here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "kdtree/kdtree.h"
#include "kdtree/triangle_intersect.h"
#include "node.h"

namespace kdt::detail {

using Float4 = float __attribute__((vector_size(16)));
using Int4 = std::int32_t __attribute__((vector_size(16)));

/// Whether any lane of the mask (each lane all ones or all zeros, as comparisons give) is set.
/// On x86 one movmskps: GCC compiles the portable form to four lane extractions and three ORs,
/// and this test runs several times in every packet step and every four-wide test.
inline bool anyLane(Int4 m) {
#if defined(__SSE2__)
  return _mm_movemask_ps(reinterpret_cast<__m128>(m)) != 0;
#else
  return (m[0] | m[1] | m[2] | m[3]) != 0;
#endif
}

/// std::fabs lane by lane: the sign bit cleared, so that −0 gives +0 as it does.
inline Float4 abs4(Float4 x) {
  Int4 bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits &= 0x7FFFFFFF;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

struct LaneHit {
  int lane = -1;  ///< the lane of the closest hit (AnyHit: of a hit), −1 for none
  float t = 0.0f, u = 0.0f, v = 0.0f;
};

/// Four triangles of a leaf with their ids; a short group repeats its last triangle.
struct Group {
  const Triangle* tri[4];
  std::uint32_t id[4];
};

/// Entries i to i + 3 of the n in the packed leaf at `leaf` (node.h), as a group: the last triangle
/// fills the lanes left over (even a leaf of one or two triangles measured no slower that way than
/// with the scalar test).
[[gnu::always_inline]] inline Group leafGroup(const std::uint64_t* leaf, const LeafTriangles& tris,
                                              std::uint32_t i, std::uint32_t n) {
  Group group;
  for (std::uint32_t k = 0; k < 4; ++k) {
    const LeafTriangle& stored = tris[leafEntry(leaf, std::min(i + k, n - 1))];
    group.tri[k] = &stored.triangle;
    group.id[k] = stored.id;
  }
  return group;
}

/// The four triangles through the scalar test: the rare path, kept out of line so that the
/// common one stays short.
template <bool AnyHit>
[[gnu::noinline, gnu::cold]] LaneHit intersectOneByOne(const WatertightRay& r, const Group& g,
                                                       float tMin, float tMax,
                                                       std::uint32_t idAtTMax) {
  LaneHit hit;
  float bestT = tMax;
  std::uint32_t bestId = idAtTMax;
  for (int lane = 0; lane < 4; ++lane) {
    float t, u, v;
    if (!intersectWatertight(r, *g.tri[lane], tMin, tMax, t, u, v)) continue;
    if (!hitPrecedes(t, g.id[lane], bestT, bestId)) continue;
    hit = {lane, t, u, v};
    if constexpr (AnyHit) return hit;
    bestT = t;
    bestId = g.id[lane];
  }
  return hit;
}

/// A group's vertices lane by lane, v[vertex][axis]: gathered once, so that a packet's four rays
/// share the gather (36 loads into nine vectors) instead of repeating it each.
struct GroupVertices {
  Float4 v[3][3];
};

[[gnu::always_inline]] inline GroupVertices gatherVertices(const Group& g) {
  const Triangle* const* tri = g.tri;
  GroupVertices gv;
  for (int k = 0; k < 3; ++k) {
    gv.v[0][k] = Float4{tri[0]->v0[k], tri[1]->v0[k], tri[2]->v0[k], tri[3]->v0[k]};
    gv.v[1][k] = Float4{tri[0]->v1[k], tri[1]->v1[k], tri[2]->v1[k], tri[3]->v1[k]};
    gv.v[2][k] = Float4{tri[0]->v2[k], tri[1]->v2[k], tri[2]->v2[k], tri[3]->v2[k]};
  }
  return gv;
}

/// Tests the group, whose vertices `gv` holds, against the ray with t in [tMin, tMax]: the lane
/// whose hit precedes every other lane's and (tMax, idAtTMax), the closest hit so far (AnyHit: any
/// lane with a hit in range).
template <bool AnyHit>
inline LaneHit intersectWatertight4(const WatertightRay& r, const Group& g, const GroupVertices& gv,
                                    float tMin, float tMax, std::uint32_t idAtTMax) {
  if (r.inDouble) return intersectOneByOne<AnyHit>(r, g, tMin, tMax, idAtTMax);
  Float4 a[3], b[3], c[3];
  const float org[3] = {r.org.x, r.org.y, r.org.z};
  for (int k = 0; k < 3; ++k) {
    a[k] = gv.v[0][k] - org[k];
    b[k] = gv.v[1][k] - org[k];
    c[k] = gv.v[2][k] - org[k];
  }
  const Float4 ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const Float4 bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const Float4 cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  const Float4 u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;

  LaneHit hit;
  const Int4 zero = (u == 0.0f) | (v == 0.0f) | (w == 0.0f);
  if (anyLane(zero)) return intersectOneByOne<AnyHit>(r, g, tMin, tMax, idAtTMax);
  const Int4 outside =
      ((u < 0.0f) | (v < 0.0f) | (w < 0.0f)) & ((u > 0.0f) | (v > 0.0f) | (w > 0.0f));
  const Float4 det = u + v + w;
  const Float4 az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
  const Float4 t = u * az + v * bz + w * cz;
  Int4 facing = ~outside & (det != 0.0f);
  if (!anyLane(facing)) return hit;
  // Where the scalar test goes to double (a subnormal det or z-distance), so do the four. One
  // comparison of the least of the four values finds the groups to look at; a z-distance of
  // exactly 0 is among them but takes the scalar test's float path, as it does here.
  const auto least = [](Float4 x, Float4 y) { return x < y ? x : y; };
  constexpr float kMin = std::numeric_limits<float>::min();
  const Float4 smallest = least(least(abs4(det), abs4(az)), least(abs4(bz), abs4(cz)));
  if (anyLane(facing & (smallest < kMin))) {
    const auto sub = [](Float4 x) { return (x != 0.0f) & (abs4(x) < kMin); };
    Int4 toDouble = facing & ((abs4(det) < kMin) | sub(az) | sub(bz) | sub(cz));
    // A triangle wholly behind the origin is a miss the scalar test finds before going to double
    // (whollyBehind, triangle_intersect.h).
    const Float4 za = a[r.kz], zb = b[r.kz], zc = c[r.kz];
    const Int4 behind = r.sz > 0.0f ? (za <= 0.0f) & (zb <= 0.0f) & (zc <= 0.0f)
                                    : (za >= 0.0f) & (zb >= 0.0f) & (zc >= 0.0f);
    const Int4 skipped = tMin > 0.0f ? toDouble & behind : Int4{};
    toDouble &= ~skipped;
    if (anyLane(toDouble)) return intersectOneByOne<AnyHit>(r, g, tMin, tMax, idAtTMax);
    facing &= ~skipped;
    if (!anyLane(facing)) return hit;
  }
  // As in the scalar test, the range is checked on the quotient.
  const Float4 rcpDet = 1.0f / det;
  const Float4 tHit = t * rcpDet;
  const Int4 valid = facing & (tHit >= tMin) & (tHit <= tMax);
  if (!anyLane(valid)) return hit;
  float bestT = tMax;
  std::uint32_t bestId = idAtTMax;
  for (int lane = 0; lane < 4; ++lane) {
    if (!valid[lane] || !hitPrecedes(tHit[lane], g.id[lane], bestT, bestId)) continue;
    hit = {lane, tHit[lane], v[lane] * rcpDet[lane], w[lane] * rcpDet[lane]};
    if constexpr (AnyHit) return hit;
    bestT = tHit[lane];
    bestId = g.id[lane];
  }
  return hit;
}

/// The same for one ray, gathering the vertices itself (not for a ray that goes to the scalar
/// test anyway).
template <bool AnyHit>
inline LaneHit intersectWatertight4(const WatertightRay& r, const Group& g, float tMin, float tMax,
                                    std::uint32_t idAtTMax) {
  if (r.inDouble) return intersectOneByOne<AnyHit>(r, g, tMin, tMax, idAtTMax);
  return intersectWatertight4<AnyHit>(r, g, gatherVertices(g), tMin, tMax, idAtTMax);
}

}  // namespace kdt::detail
