#include "scene/shapes.h"

#include <cmath>
#include <numbers>

namespace kdtrace {

Mesh makeSphere(float radius, int segments) {
  Mesh mesh;
  mesh.name = "sphere";
  const int slices = segments, stacks = std::max(2, segments / 2);
  const float pi = std::numbers::pi_v<float>;
  // Vertex 0 is the north pole, then (stacks-1) rings of (slices+1) vertices (the seam column is
  // duplicated so that u runs 0..1 without wrapping), then the south pole.
  mesh.positions.push_back({0.0f, radius, 0.0f});
  mesh.normals.push_back({0.0f, 1.0f, 0.0f});
  mesh.uvs.push_back({0.5f, 1.0f});
  for (int i = 1; i < stacks; ++i) {
    const float theta = pi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float phi = 2.0f * pi * float(j) / float(slices);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      mesh.positions.push_back(radius * n);
      mesh.normals.push_back(n);
      mesh.uvs.push_back({float(j) / float(slices), 1.0f - float(i) / float(stacks)});
    }
  }
  const unsigned south = unsigned(mesh.positions.size());
  mesh.positions.push_back({0.0f, -radius, 0.0f});
  mesh.normals.push_back({0.0f, -1.0f, 0.0f});
  mesh.uvs.push_back({0.5f, 0.0f});

  const auto ring = [&](int i, int j) { return unsigned(1 + (i - 1) * (slices + 1) + j); };
  for (int j = 0; j < slices; ++j) mesh.triangles.push_back({0u, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < slices; ++j)
    mesh.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  return mesh;
}

Mesh makeBox(glm::vec3 size) {
  Mesh mesh;
  mesh.name = "box";
  const glm::vec3 h = 0.5f * size;
  // For each face: its normal and two in-plane axes u, v with u x v = normal (counter-clockwise
  // seen from outside).
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& f : faces) {
    const unsigned base = unsigned(mesh.positions.size());
    for (const glm::vec2& c : corners) {
      mesh.positions.push_back(h * (f[0] + c.x * f[1] + c.y * f[2]));
      mesh.normals.push_back(f[0]);
      mesh.uvs.push_back(0.5f * (c + 1.0f));
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  }
  return mesh;
}

Mesh makePlane(glm::vec2 size) {
  Mesh mesh;
  mesh.name = "plane";
  const glm::vec2 h = 0.5f * size;
  // Counter-clockwise seen from +Y: (-x,+z) -> (+x,+z) -> (+x,-z) -> (-x,-z).
  mesh.positions = {{-h.x, 0, h.y}, {h.x, 0, h.y}, {h.x, 0, -h.y}, {-h.x, 0, -h.y}};
  mesh.normals.assign(4, glm::vec3(0, 1, 0));
  mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

}  // namespace kdtrace
