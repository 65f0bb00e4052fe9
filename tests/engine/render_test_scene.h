// Small scenes built in code for the renderer's analytic tests.
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"

namespace kdtrace::test {

/// No lights, black background, ambient 0, one default material.
inline Scene emptyScene() {
  Scene scene;
  scene.ambient = glm::vec3(0.0f);
  scene.background = glm::vec3(0.0f);
  return scene;
}

/// A material with every term zero, to be filled in by the test.
inline Material blackMaterial() {
  Material m;
  m.ka = m.kd = m.ks = m.kr = m.kt = glm::vec3(0.0f);
  return m;
}

inline int addMaterial(Scene& scene, const Material& m) {
  scene.materials.push_back(m);
  return int(scene.materials.size()) - 1;
}

/// Quad p0 p1 p2 p3 as two triangles; its normal is (p1 - p0) × (p2 - p0).
inline void addQuad(Scene& scene, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3,
                    int material) {
  Mesh mesh;
  mesh.name = "quad" + std::to_string(scene.meshes.size());
  mesh.positions = {p0, p1, p2, p3};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.material = material;
  scene.meshes.push_back(std::move(mesh));
}

/// Horizontal square of half-size h at height y, facing +y (or -y when `down`).
inline void addHorizontalSquare(Scene& scene, float y, float h, int material, bool down = false,
                                glm::vec2 centre = glm::vec2(0.0f)) {
  const float x0 = centre.x - h, x1 = centre.x + h, z0 = centre.y - h, z1 = centre.y + h;
  if (down)
    addQuad(scene, {x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}, material);
  else
    addQuad(scene, {x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, material);
}

/// Axis-aligned box with outward-facing triangles.
inline void addBox(Scene& scene, glm::vec3 lo, glm::vec3 hi, int material) {
  const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                          {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  Mesh mesh;
  mesh.name = "box" + std::to_string(scene.meshes.size());
  mesh.positions.assign(c, c + 8);
  mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  mesh.material = material;
  scene.meshes.push_back(std::move(mesh));
}

inline Light pointLight(glm::vec3 position, glm::vec3 intensity, bool inverseSquare = false) {
  Light l;
  l.type = Light::Type::Point;
  l.position = position;
  l.intensity = intensity;
  l.inverseSquare = inverseSquare;
  return l;
}

/// A camera at (0, height, 0) looking straight down with image-up = -z: pixel (x, y) sees the
/// plane y = 0 at groundPoint(x, y).
struct TopDownCamera {
  float height = 5.0f, fovY = 60.0f;
  int size = 33;
  Camera camera() const {
    Camera c;
    c.position = {0.0f, height, 0.0f};
    c.lookAt = {0.0f, 0.0f, 0.0f};
    c.up = {0.0f, 0.0f, -1.0f};
    c.fovY = fovY;
    c.width = c.height = size;
    return c;
  }
  glm::vec3 groundPoint(int x, int y) const {
    const double t = std::tan(fovY * M_PI / 360.0);
    const double sx = (2.0 * (x + 0.5) / size - 1.0) * t, sy = (1.0 - 2.0 * (y + 0.5) / size) * t;
    return {float(height * sx), 0.0f, float(-height * sy)};
  }
};

/// One sample per pixel at its centre: the closed-form tests look at exact pixel rays.
inline RenderSettings exactSettings(int threads = 1) {
  RenderSettings s;
  s.spp = 1;
  s.aa = AaPattern::Grid;
  s.threads = threads;
  s.tileSize = 8;
  return s;
}

inline AcceleratorOptions bruteForce() {
  AcceleratorOptions o;
  o.kind = AcceleratorKind::BruteForce;
  return o;
}

/// A Phong material with k_a = k_d and the given reflection and transmission weights.
inline Material material(glm::vec3 kd, glm::vec3 ks, float shininess, glm::vec3 kr, glm::vec3 kt) {
  Material m = blackMaterial();
  m.ka = kd;
  m.kd = kd;
  m.ks = ks;
  m.shininess = shininess;
  m.kr = kr;
  m.kt = kt;
  return m;
}

/// A matte floor, a mirror with k_d = k_s = 0, a glass box with k_d = 0 but k_s > 0, a purely
/// specular plate with shininess 0 (pow(0, 0) = 1: its highlight is never zero), a light of zero
/// intensity and a light exactly in the floor's tangent plane.
inline Scene mixedScene() {
  Scene scene = emptyScene();
  scene.ambient = glm::vec3(0.1f);
  scene.background = {0.2f, 0.3f, 0.5f};
  const int floor = addMaterial(
      scene, material(glm::vec3(0.6f), glm::vec3(0.2f), 16.0f, glm::vec3(0.0f), glm::vec3(0.0f)));
  const int mirror = addMaterial(scene, material(glm::vec3(0.0f), glm::vec3(0.0f), 32.0f,
                                                 {0.9f, 0.6f, 0.3f}, glm::vec3(0.0f)));
  const int glass = addMaterial(
      scene, material(glm::vec3(0.0f), glm::vec3(0.5f), 64.0f, glm::vec3(0.05f), glm::vec3(0.9f)));
  const int plate = addMaterial(
      scene, material(glm::vec3(0.0f), glm::vec3(0.3f), 0.0f, glm::vec3(0.0f), glm::vec3(0.0f)));
  addHorizontalSquare(scene, 0.0f, 6.0f, floor);
  addQuad(scene, {-3.0f, 0.0f, -2.0f}, {3.0f, 0.0f, -2.5f}, {3.0f, 3.0f, -2.5f},
          {-3.0f, 3.0f, -2.0f}, mirror);
  addBox(scene, {0.3f, 0.0f, -0.5f}, {1.3f, 1.0f, 0.5f}, glass);
  addQuad(scene, {-1.8f, 0.2f, 0.5f}, {-0.6f, 0.2f, 0.5f}, {-0.6f, 1.4f, 0.0f}, {-1.8f, 1.4f, 0.0f},
          plate);
  scene.lights.push_back(pointLight({2.0f, 4.0f, 3.0f}, {0.9f, 0.8f, 0.7f}));
  scene.lights.push_back(pointLight({-3.0f, 2.0f, 2.0f}, {6.0f, 6.0f, 6.0f}, true));
  scene.lights.push_back(pointLight({0.0f, 3.0f, 1.0f}, glm::vec3(0.0f)));
  scene.lights.push_back(pointLight({4.0f, 0.0f, 4.0f}, glm::vec3(1.0f)));  // y = 0: tangent
  scene.camera.position = {0.5f, 2.0f, 5.0f};
  scene.camera.lookAt = {0.0f, 0.7f, 0.0f};
  scene.camera.width = 48;
  scene.camera.height = 36;
  return scene;
}

}  // namespace kdtrace::test
