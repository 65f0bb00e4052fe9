// Sutherland & Hodgman (1974) polygon clipping against the six planes of a box.
#include "clip.h"

#include <array>
#include <cmath>
#include <limits>

namespace kdt::detail {
namespace {

struct DVec {
  double v[3];
};

// A triangle clipped by six planes has at most 3 + 6 vertices.
using Polygon = std::array<DVec, 9>;

/// Keeps the part of `in` on the side `sign`·(p[axis] - plane) >= 0; points on the plane stay.
int clipPlane(const Polygon& in, int n, Polygon& out, int axis, double plane, double sign) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const DVec& a = in[i];
    const DVec& b = in[(i + 1) % n];
    const double da = sign * (a.v[axis] - plane), db = sign * (b.v[axis] - plane);
    if (da >= 0) out[m++] = a;
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double s = da / (da - db);
      DVec p;
      for (int k = 0; k < 3; ++k) p.v[k] = a.v[k] + s * (b.v[k] - a.v[k]);
      p.v[axis] = plane;  // exactly on the plane, whatever the interpolation's rounding
      out[m++] = p;
    }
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
  Polygon a, b;
  const Vec3 vs[3] = {tri.v0, tri.v1, tri.v2};
  for (int i = 0; i < 3; ++i) a[i] = {{vs[i].x, vs[i].y, vs[i].z}};
  int n = 3;
  for (int axis = 0; axis < 3 && n > 0; ++axis) {
    n = clipPlane(a, n, b, axis, box.lo[axis], 1.0);
    n = n > 0 ? clipPlane(b, n, a, axis, box.hi[axis], -1.0) : 0;
  }
  Aabb out;
  if (n == 0) return out;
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
