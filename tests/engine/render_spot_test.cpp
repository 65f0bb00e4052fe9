// Spot lights: glTF KHR_lights_punctual's angular falloff, in closed form, on a diffuse plane.
#include <gtest/gtest.h>

#include <cmath>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/spot_cone.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// KHR_lights_punctual, "Inner and Outer Cone Angles", in double: 1 inside, 0 outside, the
/// squared ramp in cos θ between.
double coneFalloff(double thetaDeg, double innerDeg, double outerDeg) {
  const double ci = std::cos(innerDeg * kDeg), co = std::cos(outerDeg * kDeg);
  const double t = std::clamp((std::cos(thetaDeg * kDeg) - co) / (ci - co), 0.0, 1.0);
  return t * t;
}

TEST(SpotCone, FalloffIsOneAtTheInnerAngleZeroAtTheOuterAndTheSquaredRampBetween) {
  for (const auto& [inner, outer] :
       {std::pair{0.0f, 45.0f}, std::pair{10.0f, 30.0f}, std::pair{60.0f, 89.0f}}) {
    const SpotCone c = spotCone(inner, outer);
    const auto at = [&](double deg) { return spotAttenuation(c, float(std::cos(deg * kDeg))); };
    SCOPED_TRACE(testing::Message() << "inner " << inner << ", outer " << outer);
    EXPECT_EQ(at(0.0), 1.0f) << "on the axis";
    EXPECT_NEAR(at(inner), 1.0f, 1e-5f);
    EXPECT_EQ(at(outer + 0.01), 0.0f);
    EXPECT_EQ(at(90.0), 0.0f);
    for (double f : {0.25, 0.5, 0.75}) {
      const double theta = inner + f * (outer - inner);
      EXPECT_NEAR(at(theta), coneFalloff(theta, inner, outer), 2e-5) << theta << " degrees";
    }
  }
}

TEST(SpotCone, EqualAnglesGiveAHardEdge) {
  const SpotCone c = spotCone(30.0f, 30.0f);
  EXPECT_EQ(spotAttenuation(c, float(std::cos(29.0 * kDeg))), 1.0f);
  EXPECT_EQ(spotAttenuation(c, float(std::cos(31.0 * kDeg))), 0.0f);
}

TEST(RenderSpot, DiffusePlaneUnderASpotIsLitInsideDimmedOnTheRampAndDarkOutside) {
  Scene scene = test::emptyScene();
  Material m = test::blackMaterial();
  m.kd = {0.7f, 0.6f, 0.5f};
  test::addHorizontalSquare(scene, 0.0f, 10.0f, test::addMaterial(scene, m));
  Light spot;
  spot.type = Light::Type::Spot;
  spot.position = {0.3f, 2.0f, -0.2f};  // off-centre: a flipped image would not match
  spot.direction = {0.0f, -1.0f, 0.0f};
  spot.innerAngle = 20.0f;
  spot.outerAngle = 40.0f;
  spot.intensity = {3.0f, 2.0f, 1.0f};
  scene.lights.push_back(spot);
  const test::TopDownCamera cam;
  scene.camera = cam.camera();
  const SceneGeometry geometry(scene, test::bruteForce());
  const Image image = render(scene, geometry, test::exactSettings()).image;
  int inside = 0, ramp = 0, outside = 0;
  for (int y = 0; y < cam.size; ++y)
    for (int x = 0; x < cam.size; ++x) {
      const glm::dvec3 toLight = glm::dvec3(spot.position) - glm::dvec3(cam.groundPoint(x, y));
      const double cosTheta = toLight.y / glm::length(toLight);  // to the normal and to the axis
      const double theta = std::acos(cosTheta) / kDeg;
      const glm::dvec3 want =
          glm::dvec3(spot.intensity * m.kd) * cosTheta * coneFalloff(theta, 20.0, 40.0);
      const glm::vec3 got = image.at(x, y);
      (theta < 20.0 ? inside : theta < 40.0 ? ramp : outside)++;
      for (int c = 0; c < 3; ++c) {
        if (theta > 40.0)
          EXPECT_EQ(got[c], 0.0f) << "outside the cone at " << x << "," << y;
        else
          EXPECT_NEAR(got[c], want[c], 1e-4 * want[c] + 1e-6)
              << "pixel " << x << "," << y << " at " << theta << " degrees, channel " << c;
      }
    }
  EXPECT_GT(inside, 20);
  EXPECT_GT(ramp, 20);
  EXPECT_GT(outside, 20);
}

}  // namespace
}  // namespace kdtrace
