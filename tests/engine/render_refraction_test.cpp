// Refraction against Snell's law in closed form: the lateral shift of a slab, and total internal
// reflection beyond the critical angle.
#include <gtest/gtest.h>

#include <cmath>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

using test::addMaterial;
using test::addQuad;

Material ambientOnly(glm::vec3 ka) {
  Material m = test::blackMaterial();
  m.ka = ka;
  return m;
}

Material glass(glm::vec3 kt, float ior) {
  Material m = test::blackMaterial();
  m.kt = kt;
  m.ior = ior;
  return m;
}

/// Vertical wall z = zw facing +z, bright (1) for x < edge and dark (0) beyond.
void addEdgeWall(Scene& scene, float zw, float edge) {
  const int bright = addMaterial(scene, ambientOnly(glm::vec3(1.0f)));
  const int dark = addMaterial(scene, ambientOnly(glm::vec3(0.0f)));
  addQuad(scene, {-50, -50, zw}, {edge, -50, zw}, {edge, 50, zw}, {-50, 50, zw}, bright);
  addQuad(scene, {edge, -50, zw}, {50, -50, zw}, {50, 50, zw}, {edge, 50, zw}, dark);
}

TEST(RenderRefraction, SlabShiftsAnEdgeByTheSnellLateralDisplacement) {
  const double theta0 = 30.0 * M_PI / 180.0, n = 1.5, d = 1.0, camZ = 5.0, wallZ = -3.0;
  const int width = 201;
  // The edge where the undisplaced ray of the central pixel lands, less half the expected shift,
  // so that the edge is in view with the slab and without it.
  const double edge = (camZ - wallZ) * std::tan(theta0) - 0.11;

  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(1.0f);
  scene.background = glm::vec3(0.5f);
  addEdgeWall(scene, float(wallZ), float(edge));
  const int slab = addMaterial(scene, glass(glm::vec3(1.0f), float(n)));
  addQuad(scene, {-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}, slab);  // faces +z
  addQuad(scene, {-50, -50, -d}, {-50, 50, -d}, {50, 50, -d}, {50, -50, -d}, slab);
  // One row through the horizontal plane y = 0: every ray lies in the xz-plane.
  const double halfFovX = 10.0 * M_PI / 180.0;
  const double tanHalfY = std::tan(halfFovX) / width;
  scene.camera.position = {0.0f, 0.0f, float(camZ)};
  scene.camera.lookAt =
      scene.camera.position + glm::vec3(float(std::sin(theta0)), 0.0f, float(-std::cos(theta0)));
  scene.camera.fovY = float(2.0 * std::atan(tanHalfY) * 180.0 / M_PI);
  scene.camera.width = width;
  scene.camera.height = 1;
  RenderSettings settings = test::exactSettings();
  settings.maxDepth = 2;
  const SceneGeometry geometry(scene, test::bruteForce());
  const Image image = render(scene, geometry, settings).image;

  int shifted = 0, checked = 0;
  for (int x = 0; x < width; ++x) {
    const double sx = (2.0 * (x + 0.5) / width - 1.0) * tanHalfY * width;
    const double theta = theta0 + std::atan(sx);
    const double thetaT = std::asin(std::sin(theta) / n);
    const double straight = (camZ - wallZ) * std::tan(theta);
    // Lateral displacement d·sin(θ - θ')/cos θ', measured across the ray; along the wall it is
    // that over cos θ.
    const double lateral = d * std::sin(theta - thetaT) / std::cos(thetaT);
    const double throughSlab = straight - lateral / std::cos(theta);
    if (std::fabs(throughSlab - edge) < 1e-3) continue;
    const float want = throughSlab < edge ? 1.0f : 0.0f;
    ++checked;
    if ((straight < edge) != (throughSlab < edge)) ++shifted;
    EXPECT_EQ(image.at(x, 0).x, want) << "pixel " << x << " theta " << theta << " lands at x "
                                      << throughSlab << " (edge " << edge << ")";
  }
  EXPECT_GT(checked, width - 3);
  EXPECT_GE(shifted, 8) << "the shift must span several pixels for the test to mean anything";
}

/// A glass face y = 0 whose inside is below; a floor (colour `below`) inside and a ceiling
/// (colour `above`) outside. The camera sits inside the glass and looks up at `angle` from the
/// face normal.
Scene glassCeilingScene(double angleDegrees, glm::vec3 kt, glm::vec3 below, glm::vec3 above) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(1.0f);
  scene.background = glm::vec3(0.25f);
  test::addHorizontalSquare(scene, 0.0f, 50.0f, addMaterial(scene, glass(kt, 1.5f)));
  test::addHorizontalSquare(scene, -3.0f, 50.0f, addMaterial(scene, ambientOnly(below)));
  test::addHorizontalSquare(scene, 2.0f, 50.0f, addMaterial(scene, ambientOnly(above)), true);
  const double a = angleDegrees * M_PI / 180.0;
  scene.camera.position = {0.0f, -1.0f, 0.0f};
  scene.camera.lookAt =
      scene.camera.position + glm::vec3(float(std::sin(a)), float(std::cos(a)), 0);
  scene.camera.up = {0.0f, 0.0f, 1.0f};
  scene.camera.width = scene.camera.height = 3;
  return scene;
}

TEST(RenderRefraction, TotalInternalReflectionSendsTransmissionIntoReflection) {
  const glm::vec3 kt{0.9f, 0.8f, 0.7f}, below{0.2f, 0.4f, 0.6f}, above{0.9f, 0.5f, 0.1f};
  RenderSettings settings = test::exactSettings();
  settings.maxDepth = 1;
  // Critical angle asin(1/1.5) = 41.8°: at 60° nothing leaves the glass.
  const Scene tir = glassCeilingScene(60.0, kt, below, above);
  const SceneGeometry tirGeometry(tir, test::bruteForce());
  const RenderResult tirResult = render(tir, tirGeometry, settings);
  EXPECT_EQ(tirResult.image.at(1, 1), kt * below);
  EXPECT_EQ(tirResult.rays.refraction, 0u);
  // At 20° the ray leaves and sees the ceiling.
  const Scene out = glassCeilingScene(20.0, kt, below, above);
  const SceneGeometry outGeometry(out, test::bruteForce());
  EXPECT_EQ(render(out, outGeometry, settings).image.at(1, 1), kt * above);
}

TEST(RenderRefraction, RefractedRayLandsWhereSnellsLawPredicts) {
  // A ray entering water at 45° continues at asin(sin 45° / n) from the normal, so it meets a
  // floor one unit down at depth·tan of that angle: an edge just beyond that point is seen bright,
  // just before it dark.
  const double n = 1.33, depth = 1.0;
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(1.0f);
  const int water = addMaterial(scene, glass(glm::vec3(1.0f), float(n)));
  test::addHorizontalSquare(scene, 0.0f, 50.0f, water);
  // Floor: a bright strip x < edge, dark beyond, facing up.
  const double landing = depth * std::tan(std::asin(std::sin(M_PI / 4) / n));
  const int bright = addMaterial(scene, ambientOnly(glm::vec3(1.0f)));
  const int dark = addMaterial(scene, ambientOnly(glm::vec3(0.0f)));
  for (const double offset : {-0.01, 0.01}) {
    Scene s = scene;
    const float e = float(landing + offset), y = float(-depth);
    addQuad(s, {-50, y, -50}, {-50, y, 50}, {e, y, 50}, {e, y, -50}, bright);
    addQuad(s, {e, y, -50}, {e, y, 50}, {50, y, 50}, {50, y, -50}, dark);
    s.camera.position = {-1.0f, 1.0f, 0.0f};
    s.camera.lookAt = {0.0f, 0.0f, 0.0f};
    s.camera.width = s.camera.height = 1;
    RenderSettings settings = test::exactSettings();
    settings.maxDepth = 1;
    const SceneGeometry geometry(s, test::bruteForce());
    EXPECT_EQ(render(s, geometry, settings).image.at(0, 0).x, offset > 0 ? 1.0f : 0.0f)
        << "edge at predicted landing " << landing << " + " << offset;
  }
}

}  // namespace
}  // namespace kdtrace
