// Sutherland & Hodgman (1974) polygon clipping against the six planes of a box.
#include "clip.h"

#include <array>
#include <cmath>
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

float roundDown(double d) {
  const float f = static_cast<float>(d);
  return double(f) > d ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

float roundUp(double d) {
  const float f = static_cast<float>(d);
  return double(f) < d ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

Aabb clipTriangleBounds(const Triangle& tri, const Aabb& box) {
  Polygon buffers[2];
  Polygon* cur = &buffers[0];
  Polygon* next = &buffers[1];
  const Vec3 vs[3] = {tri.v0, tri.v1, tri.v2};
  for (int i = 0; i < 3; ++i) (*cur)[i] = {{vs[i].x, vs[i].y, vs[i].z}};
  const Aabb own = tri.bounds();
  int n = 3;
  // A plane that leaves all three vertices inside would keep the polygon as it is: only the planes
  // that cut the triangle's own bounds are clipped against (mostly one or two of the six).
  for (int axis = 0; axis < 3 && n > 0; ++axis) {
    if (own.lo[axis] < box.lo[axis]) {
      n = clipPlane(*cur, n, *next, axis, box.lo[axis], 1.0);
      std::swap(cur, next);
    }
    if (n > 0 && own.hi[axis] > box.hi[axis]) {
      n = clipPlane(*cur, n, *next, axis, box.hi[axis], -1.0);
      std::swap(cur, next);
    }
  }
  Aabb out;
  if (n == 0) return out;
  const Polygon& a = *cur;
  for (int k = 0; k < 3; ++k) {
    double lo = a[0].v[k], hi = a[0].v[k];
    for (int i = 1; i < n; ++i) {
      lo = std::min(lo, a[i].v[k]);
      hi = std::max(hi, a[i].v[k]);
    }
    out.lo[k] = std::max(roundDown(lo), box.lo[k]);
    out.hi[k] = std::min(roundUp(hi), box.hi[k]);
  }
  return out;
}

}  // namespace kdt::detail
