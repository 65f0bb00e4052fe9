#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "load_warnings.h"
#include "scene_options.h"

namespace kdtrace::cli {
namespace {

struct InfoArgs {
  std::string scene;
  AcceleratorChoice accel;
};

void printScene(const Scene& s) {
  const Camera& c = s.camera;
  std::printf("scene:      %s\n", s.source.string().c_str());
  std::printf("camera:     (%g, %g, %g) -> (%g, %g, %g), fov_y %g, %dx%d\n", c.position.x,
              c.position.y, c.position.z, c.lookAt.x, c.lookAt.y, c.lookAt.z, c.fovY, c.width,
              c.height);
  std::printf("ambient:    (%g, %g, %g)\n", s.ambient.x, s.ambient.y, s.ambient.z);
  std::printf("lights:     %zu\n", s.lights.size());
  std::printf("materials:  %zu\n", s.materials.size());
  std::printf("textures:   %zu\n", s.textures.size());
  std::printf("meshes:     %zu\n", s.meshes.size());
  for (const Mesh& m : s.meshes)
    std::printf("  %-24s %8zu triangles %8zu vertices  material %s%s\n", m.name.c_str(),
                m.triangles.size(), m.positions.size(), s.materials.at(m.material).name.c_str(),
                m.instanced ? "  (instanced)" : "");
  std::printf("instances:  %zu\n", s.instances.size());
  // Stored: each mesh once; drawn: what the instances make of them (the same without instances).
  std::printf("triangles:  %zu stored, %zu drawn\n", s.triangleCount(), s.drawnTriangleCount());
  std::printf("degenerate triangles dropped: %zu\n", s.loadStats.degenerateTrianglesDropped);
  std::printf("meshes with computed normals: %zu\n", s.loadStats.normalsComputed);
  std::printf("load warnings: %zu\n", s.loadStats.warnings.size());
}

int runInfo(const InfoArgs& args) {
  const Scene scene =
      loadScene(args.scene.empty() ? defaultScenePath() : std::filesystem::path(args.scene));
  printLoadWarnings(scene);
  printScene(scene);
  const SceneGeometry geometry(scene, args.accel.options(0));
  std::printf("accelerator: %s\n", geometry.accelerator().name().c_str());
  for (const auto& [key, value] : geometry.accelerator().statistics())
    std::printf("  %-24s %s\n", key.c_str(), value.c_str());
  return 0;
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Print a scene's statistics and its kd-tree's");
  cmd->add_option("scene", args->scene, "Scene file; default: scenes/default.json");
  addAcceleratorOptions(*cmd, args->accel);
  cmd->callback([args] { runInfo(*args); });
}

}  // namespace kdtrace::cli
