#include "orbit_camera.h"

#include <random>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "view_projection.h"

namespace kdtrace::ui {
namespace {

Camera sceneCamera() {
  Camera c;
  c.position = {1.0f, 2.0f, 6.0f};
  c.lookAt = {0.5f, 0.0f, -1.0f};
  c.up = {0.0f, 1.0f, 0.0f};
  c.fovY = 50.0f;
  return c;
}

TEST(OrbitCamera, OrbitKeepsTargetAndDistanceAndStaysOffThePole) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> drag(-400.0f, 400.0f);
  OrbitCamera orbit(sceneCamera());
  const Camera start = orbit.camera(640, 480);
  const float distance = glm::length(start.position - start.lookAt);
  for (int i = 0; i < 500; ++i) {
    const float dx = drag(rng), dy = drag(rng);
    orbit.orbit(dx, dy, 480);
    const Camera c = orbit.camera(640, 480);
    ASSERT_NEAR(glm::length(c.position - c.lookAt), distance, 1e-3f) << "drag " << dx << "," << dy;
    ASSERT_LT(glm::length(c.lookAt - start.lookAt), 1e-6f);
    const glm::vec3 dir = glm::normalize(c.lookAt - c.position);
    ASSERT_LT(std::abs(glm::dot(dir, c.up)), 0.99999f) << "drag " << dx << "," << dy;
  }
}

TEST(OrbitCamera, HorizontalDragAcrossWindowHeightTurnsHalfway) {
  OrbitCamera orbit(sceneCamera());
  const Camera before = orbit.camera(640, 480);
  orbit.orbit(480.0f, 0.0f, 480);
  const Camera after = orbit.camera(640, 480);
  glm::vec3 a = before.position - before.lookAt, b = after.position - after.lookAt;
  a.y = b.y = 0.0f;
  EXPECT_NEAR(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1e-4f);
  EXPECT_NEAR(before.position.y, after.position.y, 1e-4f);
}

TEST(OrbitCamera, PannedTargetFollowsTheCursor) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> drag(-200.0f, 200.0f);
  for (int i = 0; i < 50; ++i) {
    OrbitCamera orbit(sceneCamera());
    const glm::vec3 target = orbit.camera(640, 480).lookAt;
    const float dx = drag(rng), dy = drag(rng);
    orbit.pan(dx, dy, 480);
    const glm::vec2 p = projectToPixel(orbit.camera(640, 480), target);
    EXPECT_NEAR(p.x, 320.0f + dx, 1e-2f) << "pan " << dx << "," << dy;
    EXPECT_NEAR(p.y, 240.0f + dy, 1e-2f) << "pan " << dx << "," << dy;
  }
}

TEST(OrbitCamera, ZoomScalesDistanceAndResetRestoresTheSceneCamera) {
  OrbitCamera orbit(sceneCamera());
  const Camera start = orbit.camera(320, 200);
  orbit.zoom(2.0f);
  const Camera zoomed = orbit.camera(320, 200);
  EXPECT_NEAR(glm::length(zoomed.position - zoomed.lookAt),
              0.81f * glm::length(start.position - start.lookAt), 1e-4f);
  orbit.orbit(33.0f, -12.0f, 200);
  orbit.pan(5.0f, 9.0f, 200);
  orbit.reset();
  const Camera back = orbit.camera(320, 200);
  EXPECT_EQ(back.position, start.position);
  EXPECT_EQ(back.lookAt, start.lookAt);
  EXPECT_EQ(back.fovY, start.fovY);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 200);
}

}  // namespace
}  // namespace kdtrace::ui
