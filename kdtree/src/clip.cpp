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

/// The next float above a finite `f`, by its bits (std::nextafter is a library call, and the clip
/// rounds six bounds per triangle).
float nextUp(float f) {
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  const auto u = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? u + 1 : u - 1);
}

float roundDown(double d) {
  const float f = static_cast<float>(d);
  return double(f) > d ? -nextUp(-f) : f;
}

float roundUp(double d) {
  const float f = static_cast<float>(d);
  return double(f) < d ? nextUp(f) : f;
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

/// The polygon's bounds rounded outward to float and limited to `box`.
Aabb boundsWithin(const Polygon& a, int n, const Aabb& box) {
  Aabb out;
  if (n == 0) return out;
  const float boxLo[3] = {box.lo.x, box.lo.y, box.lo.z}, boxHi[3] = {box.hi.x, box.hi.y, box.hi.z};
  float lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    double l = a[0].v[k], h = a[0].v[k];
    for (int i = 1; i < n; ++i) {
      l = std::min(l, a[i].v[k]);
      h = std::max(h, a[i].v[k]);
    }
    lo[k] = std::max(roundDown(l), boxLo[k]);
    hi[k] = std::min(roundUp(h), boxHi[k]);
  }
  out.lo = {lo[0], lo[1], lo[2]};
  out.hi = {hi[0], hi[1], hi[2]};
  return out;
}

}  // namespace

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
  Aabb leftBox = box, rightBox = box;
  leftBox.hi[axis] = pos;
  rightBox.lo[axis] = pos;
  Polygon side;
  const int nl = clipPlane(*cur, n, side, axis, pos, -1.0);
  out.left = boundsWithin(side, nl, leftBox);
  const int nr = clipPlane(*cur, n, side, axis, pos, 1.0);
  out.right = boundsWithin(side, nr, rightBox);
  return out;
}

}  // namespace kdt::detail
