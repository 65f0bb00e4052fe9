// Sutherland & Hodgman (1974) polygon clipping against the six planes of a box.
#include "clip.h"

#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <utility>

namespace kdt::detail {
namespace {

struct DVec {
  double v[3];
};

// A triangle clipped by six planes has at most 3 + 6 vertices.
using Polygon = std::array<DVec, 9>;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Keeps the part of `in` on the side `sign`·(p[axis] - plane) >= 0; points on the plane stay.
/// Each edge runs from the previous vertex to the current one, so the output is the usual
/// Sutherland–Hodgman polygon rotated by one vertex: the same points, found from the same edges.
int clipPlane(const Polygon& in, int n, Polygon& out, int axis, double plane, double sign) {
  int m = 0;
  double da = sign * (in[n - 1].v[axis] - plane);
  for (int i = 0; i < n; ++i) {
    const DVec& a = in[i == 0 ? n - 1 : i - 1];
    const DVec& b = in[i];
    const double db = sign * (b.v[axis] - plane);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double s = da / (da - db);
      DVec p;
      for (int k = 0; k < 3; ++k) p.v[k] = a.v[k] + s * (b.v[k] - a.v[k]);
      p.v[axis] = plane;  // exactly on the plane, whatever the interpolation's rounding
      out[m++] = p;
    }
    if (db >= 0) out[m++] = b;
    da = db;
  }
  return m;
}

/// The triangle as a polygon, clipped to `box`: only the planes that cut the triangle's own bounds
/// are clipped against (mostly one or two of the six), since one that leaves all three vertices
/// inside would keep the polygon as it is. Returns the vertex count (0: nothing inside).
int clipToBox(const Triangle& tri, const Aabb& box, Polygon*& cur, Polygon*& next) {
  const Vec3 vs[3] = {tri.v0, tri.v1, tri.v2};
  // Plain arrays: Vec3's operator[] is a chain of selects.
  float ownLo[3], ownHi[3];
  const float boxLo[3] = {box.lo.x, box.lo.y, box.lo.z}, boxHi[3] = {box.hi.x, box.hi.y, box.hi.z};
  for (int i = 0; i < 3; ++i) (*cur)[i] = {{vs[i].x, vs[i].y, vs[i].z}};
  for (int k = 0; k < 3; ++k) {
    const float a = float((*cur)[0].v[k]), b = float((*cur)[1].v[k]), c = float((*cur)[2].v[k]);
    ownLo[k] = std::min(a, std::min(b, c));
    ownHi[k] = std::max(a, std::max(b, c));
  }
  int n = 3;
  for (int axis = 0; axis < 3 && n > 0; ++axis) {
    if (ownLo[axis] < boxLo[axis]) {
      n = clipPlane(*cur, n, *next, axis, boxLo[axis], 1.0);
      std::swap(cur, next);
    }
    if (n > 0 && ownHi[axis] > boxHi[axis]) {
      n = clipPlane(*cur, n, *next, axis, boxHi[axis], -1.0);
      std::swap(cur, next);
    }
  }
  return n;
}

/// The bounds of points in double, gathered one point at a time.
struct Bounds {
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  bool any = false;

  void add(const DVec& p) {
    any = true;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p.v[k]);
      hi[k] = std::max(hi[k], p.v[k]);
    }
  }
  /// Rounded outward to float, so that rounding only makes them larger, and limited to `box`;
  /// empty for no point.
  Aabb within(const Aabb& box) const {
    Aabb out;
    if (!any) return out;
    const float boxLo[3] = {box.lo.x, box.lo.y, box.lo.z};
    const float boxHi[3] = {box.hi.x, box.hi.y, box.hi.z};
    float l[3], h[3];
    for (int k = 0; k < 3; ++k) {
      l[k] = std::max(floatBelow(lo[k]), boxLo[k]);
      h[k] = std::min(floatAbove(hi[k]), boxHi[k]);
    }
    out.lo = {l[0], l[1], l[2]};
    out.hi = {h[0], h[1], h[2]};
    return out;
  }
};

/// The polygon's bounds rounded outward to float and limited to `box`.
Aabb boundsWithin(const Polygon& a, int n, const Aabb& box) {
  Bounds b;
  for (int i = 0; i < n; ++i) b.add(a[i]);
  return b.within(box);
}

}  // namespace

// Whether the nearest float overshot is a coin toss, so the step to the next float is taken by
// arithmetic on the bits rather than by a branch (2% of the 1M build, docs/kdtree.md).
// The float nearest a finite d keeps d's sign, −0 included, and stepping its bits by one away from
// zero gives the next float in that direction: −0 + 1 is −denorm_min and +0 + 1 is +denorm_min.
float floatBelow(double d) {
  const float f = static_cast<float>(d);
  const auto u = std::bit_cast<std::uint32_t>(f);
  const std::uint32_t over = double(f) > d, negative = u >> 31;
  // Toward −∞: one step up in magnitude for a negative float, one down for a positive one (never
  // +0, which cannot be above d unless d < 0, and then f is −0).
  return std::bit_cast<float>(u + over * (2 * negative - 1));
}

float floatAbove(double d) {
  const float f = static_cast<float>(d);
  const auto u = std::bit_cast<std::uint32_t>(f);
  const std::uint32_t under = double(f) < d, negative = u >> 31;
  return std::bit_cast<float>(u + under * (1 - 2 * negative));
}

Aabb clipTriangleBounds(const Triangle& tri, const Aabb& box) {
  Polygon buffers[2];
  Polygon* cur = &buffers[0];
  Polygon* next = &buffers[1];
  const int n = clipToBox(tri, box, cur, next);
  return boundsWithin(*cur, n, box);
}

SplitBounds clipTriangleBoundsSplit(const Triangle& tri, const Aabb& box, int axis, float pos) {
  Polygon buffers[2];
  Polygon* cur = &buffers[0];
  Polygon* next = &buffers[1];
  const int n = clipToBox(tri, box, cur, next);
  SplitBounds out;
  if (n == 0) return out;
  // Both sides in one pass over the polygon's edges, each crossing point computed once for both:
  // the points, and the order in which they are met, are those of clipping each side with
  // clipPlane (its signed distances for the side below are the negated ones, and negation is
  // exact), so the bounds are the same bits.
  Bounds side[2];
  const Polygon& p = *cur;
  const double plane = pos;
  double da = p[n - 1].v[axis] - plane;
  for (int i = 0; i < n; ++i) {
    const DVec& a = p[i == 0 ? n - 1 : i - 1];
    const DVec& b = p[i];
    const double db = b.v[axis] - plane;
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double s = da / (da - db);
      DVec c;
      for (int k = 0; k < 3; ++k) c.v[k] = a.v[k] + s * (b.v[k] - a.v[k]);
      c.v[axis] = plane;
      side[0].add(c);
      side[1].add(c);
    }
    if (db <= 0) side[0].add(b);
    if (db >= 0) side[1].add(b);
    da = db;
  }
  Aabb leftBox = box, rightBox = box;
  leftBox.hi[axis] = pos;
  rightBox.lo[axis] = pos;
  out.left = side[0].within(leftBox);
  out.right = side[1].within(rightBox);
  return out;
}

}  // namespace kdt::detail
