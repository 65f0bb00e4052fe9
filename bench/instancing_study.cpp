// Instancing against flattening, for bench/instancing.sh ("Instancing" in docs/performance.md):
// COUNT copies of MESH (each with its own turn about +Y and scale, on a grid over a floor) traced
// through the two-level tracer, and with --flat 1 also as the same scene flattened
// (kdtrace::flattenInstances), the two renders alternating within each repeat.
//
//   instancing_study MESH COUNT [--width 256 --height 256 --spp 1 --threads 0 --repeats 3
//                                --flat 0 --out IMAGE.png]
//
// One line of key=value figures: the mesh's load time, the build time of each structure (the
// scene's other work excluded), the fastest render of each, the images' difference (pixels whose
// 8-bit sRGB value differs, the largest difference, and the pixel-centre rays whose first hit is
// another triangle) and the process's peak memory
// (getrusage), which bench/instancing.sh compares between runs.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "kdtrace/error.h"
#include "kdtrace/flatten.h"
#include "kdtrace/image_io.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_bounds.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace::study {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The mesh file's meshes as instanced meshes, COUNT placements on a square grid, a floor and two
/// lights, and a camera that sees the whole grid from above one side.
Scene gridScene(Scene mesh, int count) {
  Scene scene = std::move(mesh);
  for (Mesh& m : scene.meshes) m.instanced = true;
  const std::uint32_t meshes = std::uint32_t(scene.meshes.size());
  Bounds object;
  for (const Mesh& m : scene.meshes) object.extend(meshBounds(m));
  const glm::vec3 size = object.hi - object.lo;
  const float spacing = 1.3f * std::max(size.x, size.z);
  const int side = int(std::ceil(std::sqrt(double(count))));
  for (int i = 0; i < count; ++i) {
    const float angle = 2.39996f * float(i);  // the golden angle: no two neighbours turned alike
    const float scale = 0.8f + 0.4f * float((i * 37) % 101) / 100.0f;
    const glm::vec3 at((float(i % side) - 0.5f * float(side - 1)) * spacing, 0.0f,
                       (float(i / side) - 0.5f * float(side - 1)) * spacing);
    const float c = std::cos(angle) * scale, s = std::sin(angle) * scale;
    glm::mat4 m(1.0f);
    m[0] = {c, 0.0f, -s, 0.0f};
    m[1] = {0.0f, scale, 0.0f, 0.0f};
    m[2] = {s, 0.0f, c, 0.0f};
    const glm::vec3 foot(0.5f * (object.lo.x + object.hi.x), object.lo.y,
                         0.5f * (object.lo.z + object.hi.z));
    m[3] = glm::vec4(at - glm::mat3(m) * foot, 1.0f);
    scene.instances.push_back({0, meshes, m});
  }
  const float half = 0.5f * float(side) * spacing;
  Mesh floor;
  floor.name = "floor";
  floor.positions = {{-half, 0, -half}, {-half, 0, half}, {half, 0, half}, {half, 0, -half}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  scene.meshes.push_back(floor);
  Light key;
  key.position = {0.3f * half, 2.0f * half, 0.8f * half};
  key.intensity = glm::vec3(0.8f);
  scene.lights = {key};
  key.position = {-half, 0.6f * half, -0.2f * half};
  key.intensity = glm::vec3(0.3f);
  scene.lights.push_back(key);
  scene.camera.lookAt = {0.0f, 0.0f, 0.0f};
  scene.camera.position = {0.0f, 1.1f * half + 2.0f * size.y, 1.6f * half + 2.0f * size.z};
  scene.camera.fovY = 50.0f;
  return scene;
}

std::pair<int, int> difference(const Image& a, const Image& b) {
  int pixels = 0, worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(linearToSrgb8(a.rgb[i][c])) - int(linearToSrgb8(b.rgb[i][c]))));
    pixels += d > 0;
    worst = std::max(worst, d);
  }
  return {pixels, worst};
}

int run(int argc, char** argv) {
  if (argc < 3 || (argc - 3) % 2 != 0)
    throw InputError("instancing_study", "usage: instancing_study MESH COUNT [--key value]...");
  std::map<std::string, double> opt = {{"--width", 256}, {"--height", 256}, {"--spp", 1},
                                       {"--threads", 0}, {"--repeats", 3},  {"--flat", 0}};
  std::string out;
  for (int i = 3; i < argc; i += 2) {
    if (std::string(argv[i]) == "--out")
      out = argv[i + 1];
    else if (opt.count(argv[i]))
      opt[argv[i]] = std::stod(argv[i + 1]);
    else
      throw InputError("instancing_study", std::string("unknown option ") + argv[i]);
  }
  const int count = std::atoi(argv[2]);
  if (count < 1) throw InputError("instancing_study", "COUNT must be at least 1");

  auto start = Clock::now();
  Scene mesh = loadScene(argv[1]);
  const double load = since(start);
  const Scene scene = gridScene(std::move(mesh), count);
  start = Clock::now();
  const SceneGeometry geometry(scene);
  const double build = since(start);
  for (const auto& [key, value] : geometry.accelerator().statistics())
    std::fprintf(stderr, "%s: %s\n", key.c_str(), value.c_str());

  RenderSettings settings;
  settings.width = int(opt["--width"]);
  settings.height = int(opt["--height"]);
  settings.spp = int(opt["--spp"]);
  settings.threads = int(opt["--threads"]);
  settings.aovs = opt["--flat"] != 0.0;  // the primary hits' ids, to compare with the flattened
  std::printf("instances=%d drawn_triangles=%zu unique_triangles=%zu load_s=%.3f build_s=%.3f",
              count, geometry.triangleCount(), scene.triangleCount(), load, build);

  const bool flat = opt["--flat"] != 0.0;
  Scene flattened;
  std::unique_ptr<SceneGeometry> flatGeometry;
  if (flat) {
    flattened = flattenInstances(scene);
    start = Clock::now();
    flatGeometry = std::make_unique<SceneGeometry>(flattened);
    std::printf(" flat_build_s=%.3f", since(start));
  }
  double best = 1e30, bestFlat = 1e30;
  RenderResult result, flatResult;
  for (int r = 0; r < int(opt["--repeats"]); ++r) {
    result = render(scene, geometry, settings);
    best = std::min(best, result.seconds);
    if (!flat) continue;
    flatResult = render(flattened, *flatGeometry, settings);
    bestFlat = std::min(bestFlat, flatResult.seconds);
  }
  std::printf(" render_s=%.3f rays=%llu", best, (unsigned long long)result.rays.total());
  if (flat) {
    const auto [pixels, worst] = difference(result.image, flatResult.image);
    std::size_t ids = 0;
    for (std::size_t i = 0; i < result.image.primId.size(); ++i)
      ids += result.image.primId[i] != flatResult.image.primId[i];
    std::printf(
        " flat_render_s=%.3f flat_rays=%llu render_ratio=%.3f differing_pixels=%d "
        "max_8bit_difference=%d differing_primary_ids=%zu",
        bestFlat, (unsigned long long)flatResult.rays.total(), best / bestFlat, pixels, worst, ids);
  }
  if (!out.empty()) writeImage(out, result.image);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf(" peak_rss_mib=%.1f\n", double(usage.ru_maxrss) / 1024.0);
  return 0;
}

}  // namespace
}  // namespace kdtrace::study

int main(int argc, char** argv) {
  try {
    return kdtrace::study::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "instancing_study: " << e.what() << "\n";
    return 2;
  }
}
