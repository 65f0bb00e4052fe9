#include "generated_meshes.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace kdtrace::test {
namespace {

using Tri = std::array<std::uint32_t, 3>;
constexpr float kPi = std::numbers::pi_v<float>;

kdt::Vec3 normalised(kdt::Vec3 v) {
  return v * (1.0f / std::sqrt(kdt::dot(v, v)));
}

/// Two triangles per quad of a (rows + 1) × (columns + 1) vertex grid, index(i, j) giving the
/// vertex at row i and column j; with `wrap` the last column joins the first. The winding is
/// (a, c, d), (a, d, b) for a = (i, j), b = (i + 1, j), c = (i, j + 1), d = (i + 1, j + 1), whose
/// normal is ∂column × ∂row.
template <class Index>
void addGrid(std::vector<Tri>& out, int rows, int columns, bool wrap, const Index& index) {
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      const int jn = wrap ? (j + 1) % columns : j + 1;
      const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i, jn),
                          d = index(i + 1, jn);
      out.push_back({a, c, d});
      out.push_back({a, d, b});
    }
}

}  // namespace

std::vector<kdt::Triangle> IndexedMesh::soup() const {
  std::vector<kdt::Triangle> out;
  out.reserve(triangles.size());
  for (const Tri& t : triangles) out.push_back({positions[t[0]], positions[t[1]], positions[t[2]]});
  return out;
}

IndexedMesh icosphere(int levels, float radius, kdt::Vec3 centre) {
  const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<kdt::Vec3> dirs = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                 {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                 {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (kdt::Vec3& d : dirs) d = normalised(d);
  // Counter-clockwise seen from outside.
  std::vector<Tri> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    // One midpoint per edge, shared by the edge's two faces.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(dirs.size()));
      if (inserted) dirs.push_back(normalised(dirs[a] + dirs[b]));
      return it->second;
    };
    std::vector<Tri> next;
    next.reserve(faces.size() * 4);
    for (const Tri& f : faces) {
      const std::uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.insert(next.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    faces = std::move(next);
  }
  IndexedMesh mesh{"icosphere", {}, std::move(faces)};
  for (const kdt::Vec3& d : dirs) mesh.positions.push_back(centre + d * radius);
  return mesh;
}

IndexedMesh torusKnot(int p, int q, int segments, int sides, float tube) {
  auto curve = [&](float s) {
    const float r = 1.0f + 0.4f * std::cos(float(q) * s);
    return kdt::Vec3{r * std::cos(float(p) * s), r * std::sin(float(p) * s),
                     0.4f * std::sin(float(q) * s)};
  };
  IndexedMesh mesh{"torus knot", {}, {}};
  for (int i = 0; i < segments; ++i) {
    const float s = 2.0f * kPi * float(i) / float(segments), ds = 1e-3f;
    const kdt::Vec3 c = curve(s), t = normalised(curve(s + ds) - curve(s - ds));
    // The tangent always has a component in the xy plane (p·(1 − 0.4) > 0), so this frame is
    // defined everywhere and periodic.
    const kdt::Vec3 b = normalised(kdt::cross(t, {0, 0, 1})), n = kdt::cross(b, t);
    for (int j = 0; j < sides; ++j) {
      const float a = 2.0f * kPi * float(j) / float(sides);
      mesh.positions.push_back(c + (n * std::cos(a) + b * std::sin(a)) * tube);
    }
  }
  // Rows are segments (wrapping too), columns the sides; ∂side × ∂segment points outward.
  const auto index = [&](int i, int j) { return std::uint32_t((i % segments) * sides + j); };
  addGrid(mesh.triangles, segments, sides, true, index);
  return mesh;
}

IndexedMesh displacedSphere(int rings, int segments, float amplitude) {
  IndexedMesh mesh{"displaced sphere", {}, {}};
  auto vertex = [&](float theta, float phi) {
    const kdt::Vec3 d{std::sin(theta) * std::cos(phi), std::cos(theta),
                      std::sin(theta) * std::sin(phi)};
    const float r = 1.0f + amplitude * std::sin(5.0f * d.x) * std::sin(4.0f * d.y + 1.0f) *
                               std::sin(3.0f * d.z + 2.0f);
    mesh.positions.push_back(d * r);
  };
  vertex(0.0f, 0.0f);  // north pole: index 0
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j)
      vertex(kPi * float(i) / float(rings), 2.0f * kPi * float(j) / float(segments));
  vertex(kPi, 0.0f);  // south pole: the last index
  const std::uint32_t south = std::uint32_t(mesh.positions.size() - 1);
  const auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * segments + j); };
  for (int j = 0; j < segments; ++j) {
    const int jn = (j + 1) % segments;
    mesh.triangles.push_back({0, ring(1, jn), ring(1, j)});
    mesh.triangles.push_back({ring(rings - 1, j), ring(rings - 1, jn), south});
  }
  // Rows run south (∂θ), columns east (∂φ): ∂φ × ∂θ points outward.
  addGrid(mesh.triangles, rings - 2, segments, true, [&](int i, int j) { return ring(i + 1, j); });
  return mesh;
}

IndexedMesh sliverFan(int n, float height) {
  IndexedMesh mesh{"sliver fan", {{0, height, 0}, {0, -height, 0}}, {}};
  for (int j = 0; j < n; ++j) {
    const float phi = 2.0f * kPi * float(j) / float(n);
    mesh.positions.push_back({std::cos(phi), 0.0f, std::sin(phi)});
  }
  for (int j = 0; j < n; ++j) {
    const std::uint32_t r = 2 + j, rn = 2 + (j + 1) % n;
    mesh.triangles.push_back({0, rn, r});
    mesh.triangles.push_back({r, rn, 1});
  }
  return mesh;
}

IndexedMesh heightField(int cells, float amplitude) {
  IndexedMesh mesh{"height field", {}, {}};
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j) {
      const float x = -1.0f + 2.0f * float(i) / float(cells);
      const float z = -1.0f + 2.0f * float(j) / float(cells);
      const float y = amplitude * (std::sin(3.0f * x + 0.5f) * std::cos(4.0f * z) +
                                   0.3f * std::sin(11.0f * x * z) - 0.5f * std::fabs(x + z));
      mesh.positions.push_back({x, y, z});
    }
  // Rows along +x, columns along +z: ∂z × ∂x = +y.
  addGrid(mesh.triangles, cells, cells, false,
          [&](int i, int j) { return std::uint32_t(i * (cells + 1) + j); });
  return mesh;
}

std::vector<IndexedMesh> standardMeshes() {
  std::vector<IndexedMesh> meshes;
  meshes.push_back(icosphere(5, 1.5f, {0.3f, -1.7f, 2.1f}));
  meshes.push_back(torusKnot(2, 3, 512, 24));
  meshes.push_back(displacedSphere(160, 320));
  meshes.push_back(sliverFan(2048));
  meshes.push_back(heightField(128));
  return meshes;
}

}  // namespace kdtrace::test
