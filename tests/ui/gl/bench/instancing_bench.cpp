// The preview's frame time for a grid of instances of one mesh: one instanced draw call per mesh
// (what the viewer does) against one draw call per copy. Each frame is drawn into the viewer's
// offscreen image and read back, which waits for the rasteriser to finish.
// Usage: viewer_instancing_bench [INSTANCES [SEGMENTS [FRAMES [WIDTH HEIGHT]]]]
// (defaults 10000 instances of a 72-segment sphere, 5040 triangles, 5 frames, 640x480), or
// viewer_instancing_bench SCENE.json [FRAMES] for a scene file from its own camera.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gl/scene_renderer.h"
#include "gl/view_compositor.h"
#include "instanced_scene.h"
#include "kdtrace/error.h"
#include "kdtrace/scene_loader.h"
#include "offscreen_gl.h"

namespace {

using namespace kdtrace;
using namespace kdtrace::ui;

/// A square grid of copies on the ground, each turned, scaled (one in four mirrored) at random.
std::vector<glm::mat4> grid(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), scale(0.6f, 1.2f);
  const int side = int(std::ceil(std::sqrt(double(count))));
  std::vector<glm::mat4> out;
  for (int i = 0; i < count; ++i) {
    const float x = 3.0f * (float(i % side) - 0.5f * float(side));
    const float z = -3.0f * float(i / side);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), {x, 0.0f, z});
    m = glm::rotate(m, angle(rng), {0.0f, 1.0f, 0.0f});
    m = glm::scale(m, {scale(rng) * (i % 4 == 3 ? -1.0f : 1.0f), scale(rng), scale(rng)});
    out.push_back(m);
  }
  return out;
}

double medianMs(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void measure(const Scene& scene, CopyDraw mode, int frames, const char* label) {
  const ShadingParams params{scene.ambient, scene.background, scene.lights, scene.materials};
  ViewCompositor compositor;
  compositor.resize(scene.camera.width, scene.camera.height);
  const auto t0 = std::chrono::steady_clock::now();
  SceneRenderer renderer(scene, mode);
  glFinish();
  const double uploadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> times;
  for (int f = 0; f <= frames; ++f) {  // frame 0 warms up (shader compile, first touch)
    const auto start = std::chrono::steady_clock::now();
    compositor.bindPreviewTarget();
    renderer.draw(params, scene.camera);
    const std::vector<std::uint32_t> pixels = compositor.readPreview();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (f > 0) times.push_back(ms);
  }
  std::printf("%-22s upload %8.1f ms   frame median %9.1f ms  min %9.1f ms  max %9.1f ms\n", label,
              uploadMs, medianMs(times), *std::min_element(times.begin(), times.end()),
              *std::max_element(times.begin(), times.end()));
  std::fflush(stdout);
}

/// The generated grid, seen from above its front row: every copy is inside the view or near it.
Scene gridScene(int instances, int segments, int width, int height) {
  Scene scene = instancedScene(lopsidedBlob(segments), grid(instances, 7));
  const int side = int(std::ceil(std::sqrt(double(instances))));
  scene.camera.position = {0.0f, 0.6f * float(side) + 4.0f, 8.0f};
  scene.camera.lookAt = {0.0f, 0.0f, -1.2f * float(side)};
  scene.camera.fovY = 60.0f;
  scene.camera.width = width;
  scene.camera.height = height;
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  const bool file = argc > 1 && std::string(argv[1]).ends_with(".json");
  const int instances = argc > 1 && !file ? std::atoi(argv[1]) : 10000;
  const int segments = argc > 2 ? std::atoi(argv[2]) : 72;
  const int frames =
      std::max(1, file ? (argc > 2 ? std::atoi(argv[2]) : 5) : (argc > 3 ? std::atoi(argv[3]) : 5));
  const int width = argc > 5 ? std::atoi(argv[4]) : 640,
            height = argc > 5 ? std::atoi(argv[5]) : 480;
  std::string why;
  if (!haveGlContext(why)) {
    std::fprintf(stderr, "viewer_instancing_bench: no OpenGL context: %s\n", why.c_str());
    return 77;
  }
  try {
    const Scene scene = file ? loadScene(argv[1]) : gridScene(instances, segments, width, height);
    std::printf(
        "%s; %s: %zu meshes, %zu instances, %zu triangles stored, %zu drawn, %dx%d, %d "
        "frames\n",
        glRendererName().c_str(), file ? argv[1] : "grid", scene.meshes.size(),
        scene.instances.size(), scene.triangleCount(), scene.drawnTriangleCount(),
        scene.camera.width, scene.camera.height, frames);
    // Two rounds, alternating, so that neither way gets the quieter moment of a shared machine.
    for (int round = 0; round < 2; ++round) {
      measure(scene, CopyDraw::Instanced, frames, "instanced");
      measure(scene, CopyDraw::OneCallPerCopy, frames, "one call per copy");
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "viewer_instancing_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
