// The exact reference render: a small scene of generated meshes (shared edges and vertex fans
// everywhere), a mirror and glass, rendered through ExactAccelerator (CGAL exact predicates decide
// every closest hit and every shadow ray) and through the kd-tree, pixel by pixel
// (docs/exactness.md, "The exact reference render").
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../engine/render_test_scene.h"
#include "disagreement.h"
#include "generated_meshes.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"

namespace kdtrace::oracle {
namespace {

/// The generated mesh scaled by `scale` and moved by `offset`, with one material.
void addMesh(Scene& scene, const test::IndexedMesh& source, float scale, glm::vec3 offset,
             int material) {
  Mesh mesh;
  mesh.name = source.name;
  for (const kdt::Vec3& p : source.positions)
    mesh.positions.push_back(glm::vec3(p.x, p.y, p.z) * scale + offset);
  for (const auto& t : source.triangles) mesh.triangles.push_back({t[0], t[1], t[2]});
  mesh.material = material;
  scene.meshes.push_back(std::move(mesh));
}

Scene referenceScene(int width, int height) {
  Scene scene = test::emptyScene();
  scene.ambient = glm::vec3(0.1f);
  scene.background = {0.2f, 0.3f, 0.5f};
  Material clay = test::blackMaterial(), floor = test::blackMaterial();
  clay.ka = clay.kd = {0.7f, 0.4f, 0.3f};
  clay.ks = glm::vec3(0.3f);
  floor.ka = floor.kd = {0.5f, 0.6f, 0.4f};
  Material mirror = test::blackMaterial(), glass = test::blackMaterial();
  mirror.kr = glm::vec3(0.85f);
  glass.kt = glm::vec3(0.9f);
  glass.ks = glm::vec3(0.1f);
  const int clayId = test::addMaterial(scene, clay), floorId = test::addMaterial(scene, floor);
  const int mirrorId = test::addMaterial(scene, mirror), glassId = test::addMaterial(scene, glass);
  addMesh(scene, test::heightField(24, 0.15f), 3.0f, {0.0f, -0.6f, -0.5f}, floorId);
  addMesh(scene, test::icosphere(3, 0.55f, {-0.8f, 0.05f, 0.3f}), 1.0f, {}, glassId);
  addMesh(scene, test::torusKnot(2, 3, 128, 12), 0.45f, {0.85f, 0.1f, -0.2f}, clayId);
  addMesh(scene, test::sliverFan(96, 0.6f), 0.5f, {0.0f, 0.0f, -1.2f}, clayId);
  addMesh(scene, test::icosphere(2, 0.4f, {0.1f, -0.1f, 0.9f}), 1.0f, {}, mirrorId);
  // A mirror wall behind, facing the camera: the image shows the scene from behind too.
  test::addQuad(scene, {-2.5f, -0.7f, -2.2f}, {2.5f, -0.7f, -2.2f}, {2.5f, 1.8f, -2.0f},
                {-2.5f, 1.8f, -2.0f}, mirrorId);
  scene.lights.push_back(test::pointLight({1.5f, 3.0f, 2.5f}, glm::vec3(0.8f)));
  scene.lights.push_back(test::pointLight({-2.0f, 2.0f, 0.5f}, glm::vec3(0.4f)));
  scene.camera.position = {0.3f, 1.1f, 3.4f};
  scene.camera.lookAt = {0.0f, -0.1f, -0.3f};
  scene.camera.fovY = 50.0f;
  scene.camera.width = width;
  scene.camera.height = height;
  return scene;
}

bool samePixel(const Image& a, const Image& b, std::size_t i) {
  return a.rgb[i] == b.rgb[i] && a.primId[i] == b.primId[i];
}

TEST(ExactReference, KdTreeImageEqualsTheImageOfExactPredicates) {
  const int width = 48, height = 36;
  const Scene scene = referenceScene(width, height);
  RenderSettings settings = test::exactSettings(2);
  settings.aovs = true;
  ComparingAccelerator* exact = nullptr;
  AcceleratorOptions reference;
  reference.build = [&exact](std::vector<kdt::Triangle> tris) {
    auto accelerator = std::make_unique<ComparingAccelerator>(std::move(tris));
    exact = accelerator.get();
    return accelerator;
  };
  const SceneGeometry exactGeometry(scene, reference), treeGeometry(scene, {});
  const Image want = render(scene, exactGeometry, settings).image;
  const Image got = render(scene, treeGeometry, settings).image;

  // Every query the kd-tree answers differently must be explained by floating point.
  const std::vector<Disagreement> disagreements = exact->disagreements();
  std::size_t unexplained = 0;
  for (const Disagreement& d : disagreements) {
    unexplained += d.why.empty();
    std::cout << "  query disagreement: " << describe(d) << "\n";
  }
  std::size_t differing = 0, hits = 0;
  for (std::size_t i = 0; i < want.rgb.size(); ++i) {
    hits += want.primId[i] != kdt::kNoHit;
    if (samePixel(want, got, i)) continue;
    ++differing;
    std::cout << "  differing pixel " << i % width << "," << i / width << ": exact prim "
              << want.primId[i] << " rgb " << want.rgb[i].r << " " << want.rgb[i].g << " "
              << want.rgb[i].b << ", kd-tree prim " << got.primId[i] << " rgb " << got.rgb[i].r
              << " " << got.rgb[i].g << " " << got.rgb[i].b << "\n";
  }
  std::cout << width << "x" << height << ", " << scene.triangleCount() << " triangles, " << hits
            << " pixels on geometry; " << exact->closestQueries() << " closest-hit and "
            << exact->shadowQueries() << " shadow queries decided exactly; " << disagreements.size()
            << " answered differently by the kd-tree (" << unexplained << " unexplained); "
            << differing << " differing pixels\n";
  EXPECT_EQ(unexplained, 0u);
  // Each differing pixel needs a disagreeing query on its path; budget 0.1 % of the pixels.
  EXPECT_LE(differing, disagreements.size());
  EXPECT_LE(double(differing), 0.001 * double(want.rgb.size()));
  EXPECT_GT(hits, want.rgb.size() / 2) << "the scene should fill most of the image";
}

}  // namespace
}  // namespace kdtrace::oracle
