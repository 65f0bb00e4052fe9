#include "instanced_scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/mesh_utils.h"
#include "scene/shapes.h"
#include "scene/tangents.h"

namespace kdtrace::ui {

Mesh lopsidedBlob(int segments) {
  Mesh m = makeSphere(1.0f, segments);
  for (glm::vec3& p : m.positions) {
    const glm::vec3 q = p;
    // A nose along +x and a twist that is odd in x: a mirror in x yields a different shape.
    p = q * (1.0f + 0.3f * q.x * q.y) +
        glm::vec3(0.35f * std::pow(std::max(q.x, 0.0f), 3.0f), 0.25f * q.x * q.x, 0.2f * q.x * q.z);
  }
  m.normals.clear();
  computeSmoothNormals(m);
  m.name = "blob";
  return m;
}

std::vector<glm::mat4> threePlacements() {
  const glm::mat4 I(1.0f);
  const glm::mat4 turned = glm::rotate(glm::translate(I, {-2.3f, 0.0f, 0.0f}), 0.6f, {0, 1, 0});
  const glm::mat4 mirrored = glm::rotate(
      glm::scale(glm::translate(I, {0.0f, 0.1f, 0.3f}), {-1.0f, 1.0f, 1.0f}), 0.3f, {0, 1, 0});
  const glm::mat4 stretched = glm::scale(
      glm::rotate(glm::translate(I, {2.3f, 0.0f, 0.0f}), 0.4f, {0, 0, 1}), {1.4f, 0.6f, 0.9f});
  return {turned, mirrored, stretched};
}

Scene instancedScene(const Mesh& blob, const std::vector<glm::mat4>& placements) {
  Scene s;
  s.camera.position = {0.5f, 2.0f, 7.5f};
  s.camera.lookAt = {0.0f, -0.2f, 0.0f};
  s.camera.fovY = 45.0f;
  s.camera.width = 320;
  s.camera.height = 240;
  s.ambient = glm::vec3(0.12f);
  s.background = {0.2f, 0.25f, 0.3f};
  Light point;
  point.position = {3.0f, 4.0f, 5.0f};
  point.intensity = {0.9f, 0.85f, 0.8f};
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(0.6f, -1.0f, -0.4f));
  sun.intensity = {0.35f, 0.35f, 0.45f};
  s.lights = {point, sun};
  Material body;
  body.name = "body";
  body.ka = body.kd = {0.75f, 0.35f, 0.2f};
  body.ks = glm::vec3(0.5f);
  body.shininess = 24.0f;
  Material ground;
  ground.name = "ground";
  ground.ka = ground.kd = {0.4f, 0.5f, 0.4f};
  ground.ks = glm::vec3(0.0f);
  s.materials = {body, ground};
  Mesh object = blob;
  object.material = 0;
  object.instanced = true;
  s.meshes.push_back(object);
  Mesh plane = makePlane({12.0f, 8.0f});
  for (glm::vec3& p : plane.positions) p.y -= 1.4f;
  plane.material = 1;
  s.meshes.push_back(plane);
  for (const glm::mat4& m : placements) s.instances.push_back({0, 1, m});
  return s;
}

void addNormalMap(Scene& scene) {
  Texture bumps;
  bumps.name = "bumps";
  bumps.linear = true;
  bumps.width = bumps.height = 64;
  for (int y = 0; y < bumps.height; ++y)
    for (int x = 0; x < bumps.width; ++x) {
      // Tangent-space normals of ridges across u and dimples along v, encoded as (n + 1) / 2.
      const float u = 6.2831853f * float(x) / 16.0f, v = 6.2831853f * float(y) / 8.0f;
      const glm::vec3 n = glm::normalize(glm::vec3(0.6f * std::sin(u), 0.3f * std::cos(v), 1.0f));
      bumps.texels.push_back(0.5f * (n + 1.0f));
    }
  scene.textures.push_back(bumps);
  scene.materials[0].normalTexture = int(scene.textures.size()) - 1;
  scene.materials[0].normalScale = 1.2f;
  for (Mesh& m : scene.meshes)
    if (m.material == 0) computeTangents(m);
}

}  // namespace kdtrace::ui
