#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "commands.h"
#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_loader.h"
#include "progress.h"
#include "scene_options.h"

namespace kdtrace::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string output = "kdtrace.png";
  RenderSettings settings;
  AcceleratorChoice accel;
};

void checkOutputPath(const std::filesystem::path& out) {
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".exr")
    throw InputError(out.string(), "output must end in .png or .exr");
  const std::filesystem::path dir = out.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(out.string(), "folder '" + dir.string() + "' does not exist");
}

void printSummary(const Scene& scene, const SceneGeometry& geometry, const RenderResult& result,
                  int threads, const std::string& output) {
  const RayCounts& r = result.rays;
  std::fprintf(
      stderr,
      "scene:     %s\n"
      "triangles: %zu (%zu degenerate dropped at load)\n"
      "accel:     %s, built in %.3f s\n"
      "render:    %dx%d, %.3f s on %d threads, %.2f Mrays/s\n"
      "rays:      %llu primary, %llu shadow, %llu reflection, %llu refraction\n",
      scene.source.string().c_str(), geometry.triangleCount(),
      scene.loadStats.degenerateTrianglesDropped, geometry.accelerator().name().c_str(),
      geometry.accelerator().buildSeconds(), result.image.width, result.image.height,
      result.seconds, threads, result.seconds > 0 ? double(r.total()) / result.seconds * 1e-6 : 0.0,
      static_cast<unsigned long long>(r.primary), static_cast<unsigned long long>(r.shadow),
      static_cast<unsigned long long>(r.reflection), static_cast<unsigned long long>(r.refraction));
  std::printf("wrote %s\n", output.c_str());
}

int runRender(const RenderArgs& args) {
  const std::filesystem::path out = args.output;
  checkOutputPath(out);
  const std::filesystem::path scenePath =
      args.scene.empty() ? defaultScenePath() : std::filesystem::path(args.scene);
  const Scene scene = loadScene(scenePath);
  const SceneGeometry geometry(scene, args.accel.options(args.settings.threads));

  RenderSettings settings = args.settings;
  settings.aovs = settings.aovs && out.extension() == ".exr";
  Progress progress;
  RenderControl control;
  control.progress = [&progress](int done, int total, std::uint64_t rays) {
    progress.update(done, total, rays);
  };
  const RenderResult result = render(scene, geometry, settings, control);
  progress.finish();
  writeImage(out, result.image);

  const int threads = settings.threads > 0 ? settings.threads
                                           : static_cast<int>(std::thread::hardware_concurrency());
  printSummary(scene, geometry, result, threads, out.string());
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Ray trace a scene to a PNG or EXR image");
  cmd->add_option("scene", args->scene,
                  "Scene file (.json, .gltf, .glb, .obj); default: scenes/default.json");
  cmd->add_option("-o,--output", args->output,
                  "Output image (.png: 8-bit sRGB, .exr: linear float)")
      ->capture_default_str();
  addRenderSettingsOptions(*cmd, args->settings);
  addAcceleratorOptions(*cmd, args->accel);
  cmd->add_flag("--aovs", args->settings.aovs,
                "Add depth, normal and triangle-id channels (EXR output only)");
  cmd->callback([args] { runRender(*args); });
}

}  // namespace kdtrace::cli
