// Pixel values known in closed form (in the style of pbrt-v4's integrators_test): each scene is
// small enough that the Whitted sum can be written down by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

using test::addHorizontalSquare;
using test::addMaterial;

void expectColour(glm::vec3 got, glm::vec3 want, const std::string& where, float tol = 1e-5f) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], want[c], tol * std::max(1.0f, std::fabs(want[c])))
        << where << " channel " << c << ": got (" << got.x << ", " << got.y << ", " << got.z
        << "), want (" << want.x << ", " << want.y << ", " << want.z << ")";
}

using test::TopDownCamera;  // pixel (x, y) sees the plane y = 0 at groundPoint(x, y)

Material phong(glm::vec3 ka, glm::vec3 kd, glm::vec3 ks, float shininess) {
  Material m = test::blackMaterial();
  m.ka = ka;
  m.kd = kd;
  m.ks = ks;
  m.shininess = shininess;
  return m;
}

TEST(RenderAnalytic, DiffusePlaneAtTheFootOfAPointLight) {
  Scene scene = test::emptyScene();
  scene.ambient = {0.1f, 0.2f, 0.3f};
  const Material m = phong({0.5f, 0.4f, 0.3f}, {0.6f, 0.5f, 0.4f}, {0.3f, 0.2f, 0.1f}, 20.0f);
  addHorizontalSquare(scene, 0.0f, 10.0f, addMaterial(scene, m));
  const glm::vec3 intensity{0.8f, 0.6f, 0.4f};
  scene.lights.push_back(test::pointLight({0.0f, 2.0f, 0.0f}, intensity));
  const TopDownCamera cam;
  scene.camera = cam.camera();
  const SceneGeometry geometry(scene, test::bruteForce());
  const Image image = render(scene, geometry, test::exactSettings()).image;
  // At the foot N·L = 1 and the viewer sits on the reflected ray, so R·V = 1 as well.
  expectColour(image.at(16, 16), scene.ambient * m.ka + intensity * (m.kd + m.ks), "foot");
}

TEST(RenderAnalytic, DiffusePlaneFollowsCosineOverDistanceSquared) {
  Scene scene = test::emptyScene();
  scene.ambient = {0.05f, 0.05f, 0.05f};
  const Material m = phong({1.0f, 0.5f, 0.25f}, {0.7f, 0.6f, 0.5f}, glm::vec3(0.0f), 1.0f);
  addHorizontalSquare(scene, 0.0f, 10.0f, addMaterial(scene, m));
  // Off-centre in z, so that a vertically flipped image would not match.
  const glm::vec3 lightPos{0.7f, 2.0f, -1.3f}, intensity{6.0f, 5.0f, 4.0f};
  scene.lights.push_back(test::pointLight(lightPos, intensity, true));
  const TopDownCamera cam;
  scene.camera = cam.camera();
  const SceneGeometry geometry(scene, test::bruteForce());
  const Image image = render(scene, geometry, test::exactSettings()).image;
  for (int y = 0; y < cam.size; y += 4)
    for (int x = 0; x < cam.size; x += 4) {
      const glm::vec3 p = cam.groundPoint(x, y), toLight = lightPos - p;
      const float d2 = glm::dot(toLight, toLight), cosTheta = toLight.y / std::sqrt(d2);
      const glm::vec3 want = scene.ambient * m.ka + intensity * m.kd * cosTheta / d2;
      expectColour(image.at(x, y), want, "pixel " + std::to_string(x) + "," + std::to_string(y));
    }
}

TEST(RenderAnalytic, DirectionalLightGivesItsCosineAndIsBlockedAtAnyDistance) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.1f);
  const Material m = phong(glm::vec3(0.5f), {0.6f, 0.5f, 0.4f}, glm::vec3(0.0f), 1.0f);
  addHorizontalSquare(scene, 0.0f, 10.0f, addMaterial(scene, m));
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(0.0f, -2.0f, -1.0f));  // travels down and towards -z
  sun.intensity = {0.9f, 0.8f, 0.7f};
  scene.lights.push_back(sun);
  const TopDownCamera cam;
  scene.camera = cam.camera();
  const float cosTheta = 2.0f / std::sqrt(5.0f);
  {
    const SceneGeometry geometry(scene, test::bruteForce());
    expectColour(render(scene, geometry, test::exactSettings()).image.at(16, 16),
                 scene.ambient * m.ka + sun.intensity * m.kd * cosTheta, "lit");
  }
  // A small blocker 1000 units up the light's path (behind the camera) still casts the shadow.
  const glm::vec3 far = -1000.0f * sun.direction;
  addHorizontalSquare(scene, far.y, 5.0f, addMaterial(scene, m), true, {far.x, far.z});
  const SceneGeometry geometry(scene, test::bruteForce());
  expectColour(render(scene, geometry, test::exactSettings()).image.at(16, 16),
               scene.ambient * m.ka, "shadowed");
}

/// A mirror floor below, a Phong ceiling above, the light between them.
Scene mirrorScene(bool withMirror, glm::vec3 kr) {
  Scene scene = test::emptyScene();
  scene.ambient = {0.2f, 0.2f, 0.2f};
  const Material ceiling = phong({0.3f, 0.3f, 0.3f}, {0.5f, 0.6f, 0.7f}, {0.4f, 0.4f, 0.4f}, 8.0f);
  addHorizontalSquare(scene, 4.0f, 20.0f, addMaterial(scene, ceiling), true);
  if (withMirror) {
    Material mirror = test::blackMaterial();
    mirror.kr = kr;
    addHorizontalSquare(scene, 0.0f, 20.0f, addMaterial(scene, mirror));
  }
  scene.lights.push_back(test::pointLight({1.0f, 1.0f, 0.5f}, {0.9f, 0.8f, 0.7f}));
  return scene;
}

TEST(RenderAnalytic, MirrorShowsKrTimesTheDirectlySeenSurface) {
  const glm::vec3 kr{0.8f, 0.7f, 0.6f};
  const int size = 21;
  Scene real = mirrorScene(true, kr);
  real.camera.position = {0.0f, 2.0f, 0.0f};
  real.camera.lookAt = {0.0f, 0.0f, 0.0f};
  real.camera.up = {0.0f, 0.0f, -1.0f};
  real.camera.fovY = 50.0f;
  real.camera.width = real.camera.height = size;
  // The virtual camera behind the mirror sees the ceiling along the reflected rays; its image is
  // the real one flipped left to right (a reflection reverses handedness).
  Scene virtualScene = mirrorScene(false, kr);
  virtualScene.camera = real.camera;
  virtualScene.camera.position = {0.0f, -2.0f, 0.0f};
  RenderSettings settings = test::exactSettings();
  settings.maxDepth = 1;
  const SceneGeometry realGeometry(real, test::bruteForce());
  const SceneGeometry virtualGeometry(virtualScene, test::bruteForce());
  const Image seen = render(real, realGeometry, settings).image;
  const Image direct = render(virtualScene, virtualGeometry, settings).image;
  // The reflected ray starts a few ulps of the scene size off the mirror (the self-intersection
  // offset), so it meets the ceiling ~1e-4 units from the virtual ray's point: hence 1e-4.
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      expectColour(seen.at(x, y), kr * direct.at(size - 1 - x, y),
                   "pixel " + std::to_string(x) + "," + std::to_string(y), 1e-4f);

  // And the centre in closed form: the ceiling point (0, 4, 0) seen from straight below.
  const glm::vec3 p{0.0f, 4.0f, 0.0f}, n{0.0f, -1.0f, 0.0f}, v{0.0f, -1.0f, 0.0f};
  const glm::vec3 l = glm::normalize(glm::vec3(1.0f, 1.0f, 0.5f) - p);
  const glm::vec3 r = 2.0f * glm::dot(l, n) * n - l;
  const glm::vec3 ceiling =
      0.2f * glm::vec3(0.3f) +
      glm::vec3(0.9f, 0.8f, 0.7f) *
          (glm::vec3(0.5f, 0.6f, 0.7f) * glm::dot(n, l) + 0.4f * std::pow(glm::dot(r, v), 8.0f));
  expectColour(seen.at(size / 2, size / 2), kr * ceiling, "centre", 1e-4f);
}

TEST(RenderAnalytic, MirrorIsBlackWithoutSecondaryRays) {
  Scene scene = mirrorScene(true, glm::vec3(1.0f));
  scene.camera.position = {0.0f, 2.0f, 0.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.width = scene.camera.height = 5;
  RenderSettings settings = test::exactSettings();
  settings.maxDepth = 0;
  const SceneGeometry geometry(scene, test::bruteForce());
  const RenderResult result = render(scene, geometry, settings);
  expectColour(result.image.at(2, 2), glm::vec3(0.0f), "centre at depth 0");
  EXPECT_EQ(result.rays.reflection, 0u);
}

/// Plane, light above the origin, optional blocker halfway; camera off to the side so that it
/// sees the origin past the blocker.
Scene shadowScene(bool blocker, const Material& floor) {
  Scene scene = test::emptyScene();
  scene.ambient = {0.25f, 0.2f, 0.15f};
  addHorizontalSquare(scene, 0.0f, 10.0f, addMaterial(scene, floor));
  if (blocker)
    addHorizontalSquare(
        scene, 2.0f, 0.5f,
        addMaterial(scene, phong(glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(0.0f), 1.0f)));
  scene.lights.push_back(test::pointLight({0.0f, 4.0f, 0.0f}, {1.0f, 0.9f, 0.8f}));
  scene.camera.position = {3.0f, 3.0f, 0.0f};
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  scene.camera.fovY = 40.0f;
  scene.camera.width = scene.camera.height = 31;
  return scene;
}

TEST(RenderAnalytic, ShadowedPointGetsExactlyTheAmbientTerm) {
  const Material floor = phong({0.6f, 0.7f, 0.8f}, {0.5f, 0.5f, 0.5f}, {0.2f, 0.2f, 0.2f}, 10.0f);
  const Scene shadowed = shadowScene(true, floor), open = shadowScene(false, floor);
  const SceneGeometry shadowedGeometry(shadowed, test::bruteForce());
  const SceneGeometry openGeometry(open, test::bruteForce());
  const RenderSettings settings = test::exactSettings();
  const glm::vec3 ambient = shadowed.ambient * floor.ka;
  EXPECT_EQ(render(shadowed, shadowedGeometry, settings).image.at(15, 15), ambient);
  // Without the blocker the same pixel is lit: the difference is the shadow ray's doing.
  const glm::vec3 lit = render(open, openGeometry, settings).image.at(15, 15);
  EXPECT_GT(lit.x, ambient.x + 0.4f) << "unshadowed centre " << lit.x;
}

}  // namespace
}  // namespace kdtrace
