// A JSON scene's instances as the tracer draws them: a mesh file placed twice (once mirrored and
// squashed), a shape placed by instance_of and a scatter on a terrain render like the same Scene
// flattened (every instance applied to a copy of its meshes).
#include <gtest/gtest.h>

#include <algorithm>

#include "kdtrace/flatten.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_geometry.h"
#include "loader_test_util.h"
#include "render_test_scene.h"

namespace kdtrace {
namespace {

using testing::ScratchDir;

/// A closed tetrahedron, outward-wound, so that a mirrored placement must keep it outward.
const std::string kTetrahedron =
    "v 0 0 0\nv 1 0 0\nv 0 0 -1\nv 0 1 0\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

const std::string kScene = R"({
  "camera": {"position": [0, 6, 9], "look_at": [0, 0.5, 0], "fov_y": 50, "width": 96, "height": 72},
  "ambient": 0.1,
  "lights": [{"type": "directional", "direction": [-0.4, -1, -0.3], "intensity": 1}],
  "materials": {"clay": {"kd": [0.8, 0.5, 0.3]}, "glass": {"kd": 0.05, "kt": 0.8, "ior": 1.4}},
  "objects": [
    {"name": "hills", "terrain": {"noise": {"seed": 4}, "size": 10, "height": 0.6,
                                  "resolution": 32}},
    {"mesh": "tet.obj", "material": "clay", "transform": {"translate": [-2, 0.5, 0]}},
    {"mesh": "tet.obj", "material": "clay",
     "transform": {"translate": [2, 0.5, 0], "scale": [-1.5, 0.6, 1]}},
    {"name": "ball", "shape": "sphere", "radius": 0.5, "segments": 16, "material": "glass",
     "transform": {"translate": [0, 1, 1]}},
    {"instance_of": "ball", "transform": {"translate": [0, 1.5, -1.5], "scale": [1, 2, 1]}},
    {"scatter": {"of": "tet.obj", "on": "hills", "count": 60, "seed": 9, "rotate": true,
                 "scale": [0.2, 0.5]}}
  ]})";

TEST(LoaderInstancesRender, InstancedSceneRendersLikeItsFlattenedCopy) {
  ScratchDir dir;
  dir.write("tet.obj", kTetrahedron);
  const Scene instanced = loadScene(dir.write("scene.json", kScene));
  ASSERT_EQ(instanced.instances.size(), 2u + 2 + 60);
  const Scene flat = flattenInstances(instanced);
  ASSERT_EQ(flat.triangleCount(), instanced.drawnTriangleCount());
  const SceneGeometry gi(instanced), gf(flat);
  RenderSettings settings = test::exactSettings(2);
  settings.width = instanced.camera.width;
  settings.height = instanced.camera.height;
  const RenderResult ri = render(instanced, gi, settings), rf = render(flat, gf, settings);
  int differ = 0;
  for (std::size_t i = 0; i < ri.image.rgb.size(); ++i) {
    const glm::vec3 d = glm::abs(ri.image.rgb[i] - rf.image.rgb[i]);
    differ += std::max({d.x, d.y, d.z}) > 2.0f / 255.0f;
  }
  // Hits in object space round differently from world-space ones: a pixel may change where a
  // refracted path grazes an edge, no more.
  EXPECT_LE(differ, int(ri.image.rgb.size() / 200)) << differ << " pixels differ by > 2/255";
}

}  // namespace
}  // namespace kdtrace
