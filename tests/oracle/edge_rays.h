// Rays aimed exactly at the shared edges and vertices of a triangle mesh, from the side both (or
// all) triangles there face. Header-only and free of CGAL so that bench/intersect_variants_bench
// can count leaks on the same rays; the oracle tests confirm each ray exactly with CGAL.
//
// Exactness (docs/exactness.md): a float ray org + t·dir passes exactly through a point P when
// dir = P − org holds in real arithmetic. The midpoint of an edge (a, b) is not a float, so the
// ray is built from the edge's end points instead: with ea = a − org and eb = b − org both exact
// floats, dir = p·ea + q·eb (small integers p, q ≥ 1) passes through (p·a + q·b)/(p + q), a point
// strictly inside the edge, at t = 1/(p + q). Every step is checked to be exact (TwoSum in
// double, then a round trip through float) and the ray is discarded otherwise. A vertex ray is
// the case q = 0: dir = v − org, target at t = 1.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <tuple>
#include <vector>

#include "kdtree/kdtree.h"

namespace kdtrace::oracle {

struct AimedRay {
  kdt::Ray ray;
  int tDenominator = 1;                  ///< the target point is at t = 1/tDenominator exactly
  double tTarget = 1.0;                  ///< 1/tDenominator, rounded
  std::vector<std::uint32_t> triangles;  ///< the triangles that share the edge or vertex
  bool vertex = false;
};

namespace edge_rays_detail {
using Key = std::tuple<float, float, float>;
inline Key key(kdt::Vec3 p) {
  return {p.x, p.y, p.z};
}

/// x − y exactly, if that is a float (Knuth's TwoSum leaves no remainder and float keeps it).
inline std::optional<float> exactDifference(float x, float y) {
  const double s = double(x) - double(y);
  const double bp = s - double(x);
  const double err = (double(x) - (s - bp)) + (-double(y) - bp);
  if (err != 0.0 || !std::isfinite(s) || double(float(s)) != s) return std::nullopt;
  return float(s);
}

/// p·ea + q·eb exactly, if that is a float.
inline std::optional<float> exactCombination(int p, float ea, int q, float eb) {
  const double x = double(p) * ea, y = double(q) * eb;  // exact: 24 + 3 bits
  const double s = x + y;
  const double bp = s - x;
  const double err = (x - (s - bp)) + (y - bp);
  if (err != 0.0 || double(float(s)) != s) return std::nullopt;
  return float(s);
}

inline kdt::Vec3 normalOf(const kdt::Triangle& t) {
  return kdt::cross(t.v1 - t.v0, t.v2 - t.v0);
}

inline kdt::Vec3 unit(kdt::Vec3 v) {
  const float len = std::sqrt(kdt::dot(v, v));
  return len > 0.0f ? v * (1.0f / len) : kdt::Vec3{0, 0, 1};
}
}  // namespace edge_rays_detail

/// Shared edges (exactly two triangles, opposite winding) and vertex fans (three or more
/// triangles) of a triangle soup, found by exact vertex positions.
struct MeshAdjacency {
  std::vector<std::pair<kdt::Vec3, kdt::Vec3>> edges;
  std::vector<std::vector<std::uint32_t>> edgeTriangles;
  std::vector<kdt::Vec3> vertices;
  std::vector<std::vector<std::uint32_t>> fans;

  explicit MeshAdjacency(const std::vector<kdt::Triangle>& tris) {
    using edge_rays_detail::key;
    std::map<std::pair<edge_rays_detail::Key, edge_rays_detail::Key>, std::vector<std::uint32_t>>
        byEdge;
    std::map<edge_rays_detail::Key, std::vector<std::uint32_t>> byVertex;
    for (std::uint32_t i = 0; i < tris.size(); ++i) {
      if (kdt::isDegenerate(tris[i])) continue;
      const kdt::Vec3 v[3] = {tris[i].v0, tris[i].v1, tris[i].v2};
      for (int k = 0; k < 3; ++k) {
        byEdge[{key(v[k]), key(v[(k + 1) % 3])}].push_back(i);
        byVertex[key(v[k])].push_back(i);
      }
    }
    for (const auto& [e, ids] : byEdge) {
      // Exactly one triangle on each side of the edge: manifold and consistently wound.
      if (ids.size() != 1 || !(e.first < e.second)) continue;
      const auto twin = byEdge.find({e.second, e.first});
      if (twin == byEdge.end() || twin->second.size() != 1) continue;
      const auto [ax, ay, az] = e.first;
      const auto [bx, by, bz] = e.second;
      edges.push_back({{ax, ay, az}, {bx, by, bz}});
      edgeTriangles.push_back({ids[0], twin->second[0]});
    }
    for (const auto& [v, ids] : byVertex) {
      if (ids.size() < 3 || !closedFan(tris, v, ids)) continue;
      const auto [x, y, z] = v;
      vertices.push_back({x, y, z});
      fans.push_back(ids);
    }
  }

  /// Whether the fan closes around the vertex: each neighbour is reached by exactly one edge out
  /// of it and one into it. Only then does the fan cover a neighbourhood of the vertex; at a
  /// boundary vertex a ray through the vertex itself touches the closed triangles but may
  /// legitimately miss the open fan once the ray's direction is rounded.
  static bool closedFan(const std::vector<kdt::Triangle>& tris, const edge_rays_detail::Key& v,
                        const std::vector<std::uint32_t>& ids) {
    using edge_rays_detail::key;
    std::map<edge_rays_detail::Key, std::pair<int, int>> degree;
    for (std::uint32_t i : ids) {
      const kdt::Vec3 p[3] = {tris[i].v0, tris[i].v1, tris[i].v2};
      for (int k = 0; k < 3; ++k) {
        if (key(p[k]) != v) continue;
        ++degree[key(p[(k + 1) % 3])].first;
        ++degree[key(p[(k + 2) % 3])].second;
      }
    }
    for (const auto& [w, d] : degree)
      if (d.first != 1 || d.second != 1) return false;
    return true;
  }
};

/// Makes aimed rays. `faces(tri, org)` must say whether org lies strictly on the side of the
/// triangle its winding's normal points to; the oracle tests pass CGAL's exact orientation.
class AimedRayMaker {
 public:
  AimedRayMaker(const std::vector<kdt::Triangle>& tris, std::uint32_t seed)
      : tris_(tris), adjacency_(tris), rng_(seed) {
    for (const kdt::Triangle& t : tris) box_.extend(t.bounds());
    const kdt::Vec3 e = box_.extent();
    diagonal_ = std::sqrt(kdt::dot(e, e));
  }

  const MeshAdjacency& adjacency() const { return adjacency_; }

  /// One ray at a random shared edge (or vertex), or nothing if the draw was not exact or not
  /// facing; callers draw again.
  template <class Faces>
  std::optional<AimedRay> next(bool vertex, const Faces& faces) {
    if (vertex ? adjacency_.vertices.empty() : adjacency_.edges.empty()) return std::nullopt;
    const std::size_t n = vertex ? adjacency_.vertices.size() : adjacency_.edges.size();
    const std::size_t i = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
    AimedRay aimed;
    aimed.vertex = vertex;
    aimed.triangles = vertex ? adjacency_.fans[i] : adjacency_.edgeTriangles[i];
    kdt::Vec3 normal{0, 0, 0};
    for (std::uint32_t t : aimed.triangles)
      normal = normal + edge_rays_detail::unit(edge_rays_detail::normalOf(tris_[t]));
    normal = edge_rays_detail::unit(normal);
    const kdt::Vec3 a = vertex ? adjacency_.vertices[i] : adjacency_.edges[i].first;
    const kdt::Vec3 b = vertex ? a : adjacency_.edges[i].second;
    const kdt::Vec3 mid = (a + b) * 0.5f;
    std::uniform_real_distribution<float> dist(0.02f, 0.6f), jitter(-0.5f, 0.5f);
    const float s = dist(rng_) * diagonal_;
    const kdt::Vec3 org =
        mid + normal * s + kdt::Vec3{jitter(rng_), jitter(rng_), jitter(rng_)} * s;
    const int p = std::uniform_int_distribution<int>(1, 4)(rng_);
    const int q = vertex ? 0 : std::uniform_int_distribution<int>(1, 4)(rng_);
    kdt::Vec3 dir;
    for (int k = 0; k < 3; ++k) {
      const auto ea = edge_rays_detail::exactDifference(a[k], org[k]);
      const auto eb = edge_rays_detail::exactDifference(b[k], org[k]);
      if (!ea || !eb) return std::nullopt;
      const auto d = edge_rays_detail::exactCombination(p, *ea, q, *eb);
      if (!d) return std::nullopt;
      dir[k] = *d;
    }
    for (std::uint32_t t : aimed.triangles)
      if (!faces(tris_[t], org)) return std::nullopt;
    aimed.ray = {org, dir};
    aimed.tDenominator = p + q;
    aimed.tTarget = 1.0 / double(p + q);
    return aimed;
  }

 private:
  const std::vector<kdt::Triangle>& tris_;
  MeshAdjacency adjacency_;
  std::mt19937 rng_;
  kdt::Aabb box_;
  float diagonal_ = 1.0f;
};

}  // namespace kdtrace::oracle
