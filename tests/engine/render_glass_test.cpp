// Glass: Fresnel-weighted reflection and transmission (shading/fresnel.h, render/shading.h) against
// the textbook forms of the Fresnel equations, and light through glass (shadowTransmittance):
// shadows through surfaces of k_t = 0.5 are exactly half as bright per surface crossed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "render/shading.h"
#include "render_test_scene.h"
#include "shading/fresnel.h"

namespace kdtrace {
namespace {

/// Unpolarised reflectance in the angle form (Born & Wolf §1.5.2), double precision:
/// R_s = (sin(θi − θt) / sin(θi + θt))², R_p = (tan(θi − θt) / tan(θi + θt))².
double textbookFresnel(double thetaI, double nFrom, double nTo) {
  if (thetaI == 0.0) return std::pow((nTo - nFrom) / (nTo + nFrom), 2.0);
  const double sinT = nFrom / nTo * std::sin(thetaI);
  if (sinT >= 1.0) return 1.0;
  const double thetaT = std::asin(sinT);
  const double rs = std::sin(thetaI - thetaT) / std::sin(thetaI + thetaT);
  const double rp = std::tan(thetaI - thetaT) / std::tan(thetaI + thetaT);
  return 0.5 * (rs * rs + rp * rp);
}

TEST(Fresnel, NormalIncidenceReflectsNMinusOneOverNPlusOneSquaredFromEitherSide) {
  for (const float n : {1.33f, 1.5f, 2.42f}) {
    const double want = std::pow((n - 1.0) / (n + 1.0), 2.0);
    EXPECT_NEAR(fresnelDielectric(1.0f, 1.0f / n).unpolarised(), want, 1e-7) << "entering " << n;
    EXPECT_NEAR(fresnelDielectric(1.0f, n).unpolarised(), want, 1e-7) << "leaving " << n;
  }
}

TEST(Fresnel, AtBrewstersAngleThePPolarisationVanishesAndTheMeanIsHalfOfS) {
  // tan θ_B = n: R_p = 0 and R_s = cos²(2θ_B) = ((n² − 1) / (n² + 1))²; unpolarised light is the
  // equal mix of s and p, so F = R_s / 2.
  for (const double n : {1.33, 1.5, 2.42}) {
    const float cosB = float(std::cos(std::atan(n)));
    const FresnelReflectance r = fresnelDielectric(cosB, float(1.0 / n));
    const double rs = std::pow((n * n - 1.0) / (n * n + 1.0), 2.0);
    EXPECT_NEAR(r.p, 0.0f, 1e-7f) << n;
    EXPECT_NEAR(r.s, rs, 1e-6) << n;
    EXPECT_NEAR(r.unpolarised(), rs / 2.0, 1e-6) << n;
  }
}

TEST(Fresnel, MatchesTheAngleFormAtRandomAnglesAndTotallyReflectsPastTheCriticalAngle) {
  std::mt19937 rng(20230);
  std::uniform_real_distribution<double> angle(0.0, 0.5 * M_PI * 0.999), index(1.05, 2.5);
  for (int i = 0; i < 2000; ++i) {
    const double theta = angle(rng), n = index(rng);
    const float cosI = float(std::cos(theta));
    const double entering = textbookFresnel(theta, 1.0, n),
                 leaving = textbookFresnel(theta, n, 1.0);
    EXPECT_NEAR(fresnelDielectric(cosI, float(1.0 / n)).unpolarised(), entering, 2e-5)
        << "theta " << theta << ", n " << n;
    EXPECT_NEAR(fresnelDielectric(cosI, float(n)).unpolarised(), leaving, 2e-5)
        << "theta " << theta << ", n " << n << " from inside";
    if (std::sin(theta) * n > 1.0 + 1e-5) {
      EXPECT_EQ(fresnelDielectric(cosI, float(n)).unpolarised(), 1.0f) << theta << ", " << n;
    }
  }
}

/// The secondary rays of the one camera ray hitting a horizontal glass quad at `thetaDeg`.
int raysAt(const Material& glass, float thetaDeg, bool fromBelow, SecondaryRay out[2]) {
  Scene scene = test::emptyScene();
  test::addHorizontalSquare(scene, 0.0f, 10.0f, test::addMaterial(scene, glass));
  const SceneGeometry geometry(scene, test::bruteForce());
  const float t = thetaDeg * float(M_PI / 180.0), y = fromBelow ? -1.0f : 1.0f;
  const kdt::Ray ray{{-std::tan(t), y, 0.0f}, {std::sin(t), -y * std::cos(t), 0.0f}};
  const kdt::Hit hit = geometry.accelerator().intersect(ray, 0.0f, INFINITY);
  EXPECT_TRUE(hit.valid());
  const SurfaceHit surface = geometry.surface(hit);
  const HitShading s = beginShading(scene, surface, {ray.dir.x, ray.dir.y, ray.dir.z});
  RayCounts counts;
  return secondaryRays(geometry, s, {}, {}, out, counts);
}

TEST(RenderGlass, FresnelWeightsAreFTimesKrAndOneMinusFTimesKt) {
  Material glass = test::blackMaterial();
  glass.kr = {1.0f, 0.9f, 0.8f};
  glass.kt = {0.9f, 1.0f, 0.7f};
  glass.ior = 1.5f;
  glass.fresnel = true;
  // The quad faces +y: from above the ray enters (n 1 -> 1.5), from below it leaves.
  for (const bool below : {false, true})
    for (const float theta : {0.0f, 20.0f, 41.0f, 56.31f, 75.0f}) {
      SecondaryRay rays[2];
      const double f = below ? textbookFresnel(theta * M_PI / 180.0, 1.5, 1.0)
                             : textbookFresnel(theta * M_PI / 180.0, 1.0, 1.5);
      const int n = raysAt(glass, theta, below, rays);
      SCOPED_TRACE(testing::Message() << theta << " degrees, " << (below ? "leaving" : "entering"));
      if (f == 1.0) {  // total internal reflection: one ray, F = 1
        ASSERT_EQ(n, 1);
        EXPECT_EQ(rays[0].weight, glass.kr);
        continue;
      }
      ASSERT_EQ(n, 2);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(rays[0].weight[c], (1.0 - f) * glass.kt[c], 2e-6) << "refraction, " << c;
        EXPECT_NEAR(rays[1].weight[c], f * glass.kr[c], 2e-6) << "reflection, " << c;
      }
    }
}

TEST(RenderGlass, WithoutFresnelTheWeightsAreKrAndKtAsBefore) {
  Material glass = test::blackMaterial();
  glass.kr = glm::vec3(0.1f);
  glass.kt = glm::vec3(0.9f);
  SecondaryRay rays[2];
  ASSERT_EQ(raysAt(glass, 30.0f, false, rays), 2);
  EXPECT_EQ(rays[0].weight, glass.kt);
  EXPECT_EQ(rays[1].weight, glass.kr);
  ASSERT_EQ(raysAt(glass, 60.0f, true, rays), 1) << "past the critical angle of 41.8 degrees";
  EXPECT_EQ(rays[0].weight, glass.kr + glass.kt) << "total internal reflection takes k_t";
}

/// A diffuse floor at y = 0 seen from (0, 1, 0), a light above at y = 2, and between them (at
/// y = 1.5, above the camera, so that no camera ray meets it) a sheet or a closed slab.
Scene shadowScene(const Material& glass, bool slab, bool directional) {
  Scene scene = test::emptyScene();
  Material floor = test::blackMaterial();
  floor.kd = {0.8f, 0.7f, 0.6f};
  floor.ks = glm::vec3(0.3f);
  floor.shininess = 5.0f;
  test::addHorizontalSquare(scene, 0.0f, 20.0f, test::addMaterial(scene, floor));
  const int g = test::addMaterial(scene, glass);
  if (slab)
    test::addBox(scene, {-20.0f, 1.4f, -20.0f}, {20.0f, 1.6f, 20.0f}, g);
  else
    test::addHorizontalSquare(scene, 1.5f, 20.0f, g, true);
  if (directional) {
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
    sun.intensity = {0.9f, 0.8f, 0.7f};
    scene.lights.push_back(sun);
  } else {
    scene.lights.push_back(test::pointLight({0.3f, 2.0f, -0.2f}, {1.5f, 1.4f, 1.3f}, true));
  }
  test::TopDownCamera cam;
  cam.height = 1.0f;
  scene.camera = cam.camera();
  return scene;
}

/// The image of the default (wavefront) integrator, after checking that the recursive one gives
/// the same floats: both call shadowTransmittance.
Image renderOf(const Scene& scene) {
  const SceneGeometry geometry(scene, test::bruteForce());
  RenderSettings settings = test::exactSettings();
  settings.integrator = Integrator::Recursive;
  const Image recursive = render(scene, geometry, settings).image;
  settings.integrator = Integrator::Wavefront;
  const Image wavefront = render(scene, geometry, settings).image;
  EXPECT_EQ(wavefront.rgb, recursive.rgb) << "the two integrators differ";
  return wavefront;
}

Material glassOf(glm::vec3 kt, bool transmissiveShadows) {
  Material m = test::blackMaterial();
  m.kt = kt;
  m.ior = 1.5f;
  m.transmissiveShadows = transmissiveShadows;
  return m;
}

TEST(RenderGlass, ShadowThroughASheetOfKtHalfIsExactlyHalfAsBright) {
  Material opaque = test::blackMaterial();  // a material that is not there: no blocker at all
  for (const bool directional : {false, true}) {
    SCOPED_TRACE(directional ? "directional light" : "point light");
    Scene open = shadowScene(opaque, false, directional);
    open.meshes.erase(open.meshes.begin() + 1);
    const Image lit = renderOf(open);
    const Image half = renderOf(shadowScene(glassOf(glm::vec3(0.5f), true), false, directional));
    const Image quarter = renderOf(shadowScene(glassOf(glm::vec3(0.5f), true), true, directional));
    for (std::size_t i = 0; i < lit.rgb.size(); ++i) {
      ASSERT_GT(lit.rgb[i].x, 0.0f) << "pixel " << i << " is lit";
      EXPECT_EQ(half.rgb[i], 0.5f * lit.rgb[i]) << "pixel " << i << ": one surface crossed";
      EXPECT_EQ(quarter.rgb[i], 0.25f * lit.rgb[i]) << "pixel " << i << ": a slab, two surfaces";
    }
  }
}

TEST(RenderGlass, TintedGlassTintsItsShadowAndGlassWithoutTheOptionBlocks) {
  Scene open = shadowScene(test::blackMaterial(), false, false);
  open.meshes.erase(open.meshes.begin() + 1);
  const Image lit = renderOf(open);
  const glm::vec3 kt{1.0f, 0.5f, 0.25f};
  const Image tinted = renderOf(shadowScene(glassOf(kt, true), false, false));
  const Image blocked = renderOf(shadowScene(glassOf(kt, false), false, false));
  for (std::size_t i = 0; i < lit.rgb.size(); ++i) {
    EXPECT_EQ(tinted.rgb[i], kt * lit.rgb[i]) << "pixel " << i;
    EXPECT_EQ(blocked.rgb[i], glm::vec3(0.0f)) << "pixel " << i << ": ambient 0, no light";
  }
}

TEST(RenderGlass, AnOpaqueSurfaceBeyondTheGlassStillBlocks) {
  Scene scene = shadowScene(glassOf(glm::vec3(0.5f), true), false, false);
  Material wall = test::blackMaterial();
  test::addHorizontalSquare(scene, 1.8f, 20.0f, test::addMaterial(scene, wall), true);
  const Image image = renderOf(scene);
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    EXPECT_EQ(image.rgb[i], glm::vec3(0.0f)) << "pixel " << i;
}

TEST(RenderGlass, OnlyAMaterialWithTheOptionAndSomeKtLetsShadowsThrough) {
  Scene scene = test::emptyScene();
  EXPECT_FALSE(shadowsPassThrough(scene));
  test::addMaterial(scene, glassOf(glm::vec3(0.5f), false));
  test::addMaterial(scene, glassOf(glm::vec3(0.0f), true));
  EXPECT_FALSE(shadowsPassThrough(scene)) << "no material both lets light through and has k_t";
  test::addMaterial(scene, glassOf({0.0f, 0.0f, 0.1f}, true));
  EXPECT_TRUE(shadowsPassThrough(scene));
}

}  // namespace
}  // namespace kdtrace
