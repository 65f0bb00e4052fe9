#include "view_projection.h"

#include <random>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "render/camera_rays.h"

namespace kdtrace::ui {
namespace {

// The GL view must line up with the ray-traced one pixel for pixel: a point on the primary ray of
// pixel (x, y) has to project, through the GL matrices, onto that pixel's centre.
TEST(ViewProjection, GlMatricesProjectPrimaryRayPointsOntoTheirPixelCentres) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> coord(-5.0f, 5.0f), fov(10.0f, 120.0f), dist(0.5f, 20.0f);
  std::uniform_int_distribution<int> size(16, 1500);
  for (int trial = 0; trial < 200; ++trial) {
    Camera c;
    c.position = {coord(rng), coord(rng), coord(rng)};
    c.lookAt = c.position + glm::vec3(coord(rng), coord(rng), coord(rng));
    c.up = glm::normalize(glm::vec3(coord(rng), 5.0f, coord(rng)));
    c.fovY = fov(rng);
    c.width = size(rng);
    c.height = size(rng);
    const CameraFrame frame = makeCameraFrame(c, c.width, c.height);
    for (int i = 0; i < 20; ++i) {
      const int x = std::uniform_int_distribution<int>(0, c.width - 1)(rng);
      const int y = std::uniform_int_distribution<int>(0, c.height - 1)(rng);
      const glm::vec3 d = cameraDirection(frame, float(x) + 0.5f, float(y) + 0.5f);
      const glm::vec2 p = projectToPixel(c, c.position + dist(rng) * d);
      ASSERT_NEAR(p.x, float(x) + 0.5f, 2e-3f * float(c.width) / 100.0f)
          << "trial " << trial << " pixel " << x << "," << y << " fov " << c.fovY << " size "
          << c.width << "x" << c.height;
      ASSERT_NEAR(p.y, float(y) + 0.5f, 2e-3f * float(c.height) / 100.0f)
          << "trial " << trial << " pixel " << x << "," << y;
    }
  }
}

TEST(ViewProjection, DepthRangeEnclosesTheScene) {
  Scene s;
  Mesh m;
  m.positions = {{-1, -1, -1}, {1, 1, 1}, {3, -2, 0}};
  m.triangles = {{0, 1, 2}};
  s.meshes.push_back(m);
  Camera c;
  c.position = {0, 0, 10};
  const DepthRange r = depthRangeFor(s, c);
  for (const glm::vec3& p : m.positions) {
    const float z = glm::dot(p - c.position, glm::normalize(c.lookAt - c.position));
    EXPECT_GT(z, r.nearPlane) << p.x << "," << p.y << "," << p.z;
    EXPECT_LT(z, r.farPlane) << p.x << "," << p.y << "," << p.z;
  }
  EXPECT_GT(r.nearPlane, 0.0f);
}

TEST(ViewProjection, DepthRangeEnclosesInstancesAsPlaced) {
  // The instanced mesh is stored at the origin, in object space; its copies lie far from it.
  Scene s;
  Mesh m;
  m.positions = {{-1, -1, -1}, {1, 1, 1}, {1, -1, 0}};
  m.triangles = {{0, 1, 2}};
  m.instanced = true;
  s.meshes.push_back(m);
  const glm::mat4 far{{3, 0, 0, 0}, {0, -2, 0, 0}, {0, 0, 1, 0}, {5, 0, -80, 1}};
  s.instances = {{0, 1, glm::mat4(1.0f)}, {0, 1, far}};
  Camera c;
  c.position = {0, 0, 10};
  const DepthRange r = depthRangeFor(s, c);
  for (const glm::mat4& placement : {glm::mat4(1.0f), far})
    for (const glm::vec3& p : m.positions) {
      const glm::vec3 w(placement * glm::vec4(p, 1.0f));
      const float z = glm::dot(w - c.position, glm::normalize(c.lookAt - c.position));
      EXPECT_GT(z, r.nearPlane) << w.x << "," << w.y << "," << w.z;
      EXPECT_LT(z, r.farPlane) << w.x << "," << w.y << "," << w.z;
    }
}

}  // namespace
}  // namespace kdtrace::ui
