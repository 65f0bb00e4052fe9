// The preview draws instances as the same meshes flattened into world space (flattenInstances,
// which moves each copy as the loaders move a placed object) would be drawn: the pixels agree up to
// the rasteriser's rounding of the moved vertices (a pixel at an edge may go either way), for
// plain and normal-mapped materials, with a mirrored and an unevenly scaled copy.
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "instanced_scene.h"
#include "kdtrace/flatten.h"
#include "offscreen_gl.h"
#include "pixel_difference.h"

namespace kdtrace::ui {
namespace {

/// Rounding at triangle edges only: well under a percent of the pixels, and little on average.
bool alike(const PixelDifference& d) {
  return d.fractionOver < 0.003 && d.meanAbs < 0.15;
}

class InstancedPreview : public testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!haveGlContext(why)) GTEST_SKIP() << "no OpenGL context: " << why;
  }
};

TEST_F(InstancedPreview, MatchesTheFlattenedSceneWithAMirroredAndAStretchedCopy) {
  const Scene scene = instancedScene(lopsidedBlob(64), threePlacements());
  const std::vector<std::uint32_t> instanced = renderPreview(scene);
  const std::vector<std::uint32_t> flat = renderPreview(flattenInstances(scene));
  const PixelDifference d = pixelDifference(instanced, flat);
  EXPECT_TRUE(alike(d)) << "instanced against flattened (" << glRendererName() << "): " << d.text();
  // The scene is not empty: the copies cover a good part of the image.
  const Scene ground = instancedScene(lopsidedBlob(64), {});
  const PixelDifference copies = pixelDifference(instanced, renderPreview(ground));
  EXPECT_GT(copies.fractionOver, 0.1) << "copies against the ground alone: " << copies.text();
}

TEST_F(InstancedPreview, MatchesTheFlattenedSceneWithANormalMap) {
  // Normal maps decide the side by the triangle's winding: a mirrored copy must keep its object's
  // front side, as the flattened copy (winding swapped) does.
  Scene scene = instancedScene(lopsidedBlob(64), threePlacements());
  addNormalMap(scene);
  const PixelDifference d =
      pixelDifference(renderPreview(scene), renderPreview(flattenInstances(scene)));
  EXPECT_TRUE(alike(d)) << "normal-mapped, instanced against flattened (" << glRendererName()
                        << "): " << d.text();
}

TEST_F(InstancedPreview, NormalsByTheMapItselfInsteadOfItsInverseTransposeDiffer) {
  // What the comparison above would catch: the stretched copy's normals moved by A, not A^-T.
  const Scene scene = instancedScene(lopsidedBlob(64), threePlacements());
  Scene wrong = flattenInstances(scene);
  const glm::mat3 a(threePlacements()[2]), normalMatrix = glm::transpose(glm::inverse(a));
  Mesh& stretched = wrong.meshes.back();
  for (glm::vec3& n : stretched.normals)
    n = glm::normalize(a * glm::inverse(normalMatrix) * n);  // back to object space, then by A
  const PixelDifference d = pixelDifference(renderPreview(scene), renderPreview(wrong));
  EXPECT_FALSE(alike(d)) << "normals by A: " << d.text();
}

TEST_F(InstancedPreview, UnswappedWindingOfAMirroredNormalMappedCopyDiffers) {
  Scene scene = instancedScene(lopsidedBlob(64), threePlacements());
  addNormalMap(scene);
  Scene wrong = flattenInstances(scene);
  Mesh& mirrored = wrong.meshes[2];  // the ground first, then the instances' copies in order
  for (glm::uvec3& t : mirrored.triangles) std::swap(t.y, t.z);
  const PixelDifference d = pixelDifference(renderPreview(scene), renderPreview(wrong));
  EXPECT_FALSE(alike(d)) << "mirrored copy with its world winding reversed: " << d.text();
}

TEST_F(InstancedPreview, OneDrawCallPerCopyGivesTheSamePixels) {
  Scene scene = instancedScene(lopsidedBlob(48), threePlacements());
  addNormalMap(scene);
  const PixelDifference d = pixelDifference(renderPreview(scene, CopyDraw::Instanced),
                                            renderPreview(scene, CopyDraw::OneCallPerCopy));
  EXPECT_EQ(d.largest, 0) << d.text();
}

TEST_F(InstancedPreview, AnInstancedMeshThatNoInstancePlacesIsNotDrawn) {
  Scene unplaced = instancedScene(lopsidedBlob(32), {});
  Scene ground = unplaced;
  ground.meshes.erase(ground.meshes.begin());
  const PixelDifference d = pixelDifference(renderPreview(unplaced), renderPreview(ground));
  EXPECT_EQ(d.largest, 0) << d.text();
}

TEST_F(InstancedPreview, InstancesFarFromTheWorldMeshesStayInsideTheDepthRange) {
  // Only the ground is in world space; a copy far behind it must not fall past the far plane.
  const glm::mat4 far = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 3.0f, -60.0f)) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(8.0f));
  const Scene scene = instancedScene(lopsidedBlob(32), {far});
  const PixelDifference d =
      pixelDifference(renderPreview(scene), renderPreview(instancedScene(lopsidedBlob(32), {})));
  EXPECT_GT(d.fractionOver, 0.02) << "the far copy against the ground alone: " << d.text();
}

}  // namespace
}  // namespace kdtrace::ui
