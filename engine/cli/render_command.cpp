#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "commands.h"
#include "interrupt.h"
#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "kdtrace/progressive.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_loader.h"
#include "kdtrace/setting_names.h"
#include "load_warnings.h"
#include "progress.h"
#include "scene_options.h"
#include "tiles.h"
#include "time_limit.h"

namespace kdtrace::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string output = "kdtrace.png";
  RenderSettings settings;
  AcceleratorChoice accel;
  bool savePartial = false;
  WorkUnitArgs unit;  ///< --tile / --crop: render one part of the image
  double timeLimit = 0.0;
  bool timeLimited = false;  ///< --time-limit given
  bool sppGiven = false;     ///< --spp given (with --time-limit, unset means "until the limit")
  GivenSettings given;       ///< what the scene's render hints must not override
};

void checkOutputPath(const std::filesystem::path& out) {
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".exr")
    throw InputError(out.string(), "output must end in .png or .exr");
  const std::filesystem::path dir = out.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(out.string(), "folder '" + dir.string() + "' does not exist");
}

/// Refuses, before anything is allocated, an image whose buffers would not fit in this machine's
/// physical memory: 12 bytes/pixel of RGB, 3 (PNG) or 12 (EXR) more while writing, and with AOVs
/// 24 bytes/pixel more plus the 36-byte interleaved EXR pixel written out.
void checkImageMemory(int width, int height, bool aovs, bool exr) {
  const double pixels = double(width) * double(height);
  const double needed = pixels * (12.0 + (exr ? 12.0 : 3.0) + (aovs ? 60.0 : 0.0));
  const double physical = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGE_SIZE));
  if (physical > 0 && needed > physical) {
    char message[160];
    std::snprintf(message, sizeof message,
                  "a %dx%d image%s needs %.1f GiB, more than this machine's %.1f GiB of memory",
                  width, height, aovs ? " with AOVs" : "", needed / (1 << 30),
                  physical / (1 << 30));
    throw InputError("--width/--height", message);
  }
}

void printSummary(const Scene& scene, double loadSeconds, const SceneGeometry& geometry,
                  const RenderResult& result, int threads, const RenderSettings& settings,
                  const std::string& output) {
  const RayCounts& r = result.rays;
  const float minWeight = settings.minWeight;
  const std::string minWeightNote =
      minWeight > 0.0f ? ", or of path weight below " + std::to_string(minWeight) : "";
  std::fprintf(
      stderr,
      "scene:     %s, loaded in %.3f s\n"
      "triangles: %zu (%zu degenerate dropped at load)\n"
      "warnings:  %zu at load\n"
      "accel:     %s, built in %.3f s\n"
      "render:    %dx%d, %.3f s on %d threads, %.2f Mrays/s, %s integrator\n"
      "rays:      %llu primary, %llu shadow, %llu reflection, %llu refraction\n"
      "skipped:   %llu shadow, %llu reflection, %llu refraction (could not change the image%s)\n",
      scene.source.string().c_str(), loadSeconds, geometry.triangleCount(),
      scene.loadStats.degenerateTrianglesDropped, scene.loadStats.warnings.size(),
      geometry.accelerator().name().c_str(), geometry.accelerator().buildSeconds(),
      result.image.width, result.image.height, result.seconds, threads,
      result.seconds > 0 ? double(r.total()) / result.seconds * 1e-6 : 0.0,
      integratorName(settings.integrator).c_str(), static_cast<unsigned long long>(r.primary),
      static_cast<unsigned long long>(r.shadow), static_cast<unsigned long long>(r.reflection),
      static_cast<unsigned long long>(r.refraction),
      static_cast<unsigned long long>(r.skipped.shadow),
      static_cast<unsigned long long>(r.skipped.reflection),
      static_cast<unsigned long long>(r.skipped.refraction), minWeightNote.c_str());
  if (!scene.instances.empty())
    std::fprintf(stderr, "instances: %zu, placing meshes of %zu stored triangles\n",
                 scene.instances.size(), scene.triangleCount());
  std::printf("wrote %s\n", output.c_str());
}

/// Ctrl-C: without --save-partial nothing is written; with it the finished tiles are (the rest
/// black). Either way the exit code is 130.
int finishInterrupted(const RenderArgs& args, RenderResult& result, const FinishedTiles& tiles,
                      const TileRect& crop) {
  if (!args.savePartial) {
    std::fprintf(stderr, "kdtrace: interrupted, no output written (--save-partial keeps tiles)\n");
    return kInterruptedExitCode;
  }
  tiles.keepOnly(result.image);
  const AbortCleanup cleanup(args.output);
  writeRenderOutput(args.output, result.image, crop);
  std::fprintf(stderr, "kdtrace: interrupted, wrote the %zu finished tiles to %s\n", tiles.count(),
               args.output.c_str());
  return kInterruptedExitCode;
}

/// --time-limit: progressive passes; Ctrl-C keeps the finished passes only with --save-partial.
int runTimed(const RenderArgs& args, const Scene& scene, double loadSeconds,
             const SceneGeometry& geometry, const RenderSettings& settings,
             InterruptScope& interrupt) {
  interrupt.renderStarts();
  TimedRender timed = renderForTime(scene, geometry, settings, args.timeLimit, &interrupt.flag());
  if (timed.result.cancelled && !args.savePartial) {
    std::fprintf(stderr, "kdtrace: interrupted, no output written (--save-partial keeps passes)\n");
    return kInterruptedExitCode;
  }
  {
    const AbortCleanup cleanup(args.output);
    writeRenderOutput(args.output, timed.result.image, settings.crop);
  }
  const int threads = settings.threads > 0 ? settings.threads
                                           : static_cast<int>(std::thread::hardware_concurrency());
  printSummary(scene, loadSeconds, geometry, timed.result, threads, settings, args.output);
  std::fprintf(stderr, "samples:   %d per pixel%s of %d, in %d passes (--time-limit %g s)\n",
               timed.samplesDone, settings.aa == AaPattern::Adaptive ? " at most" : "",
               settings.spp, timed.passes, args.timeLimit);
  return interrupt.interrupted() ? kInterruptedExitCode : 0;
}

int runRender(const RenderArgs& args) {
  InterruptScope interrupt;
  if (args.timeLimited) checkTimeLimit(args.timeLimit);
  const std::filesystem::path out = args.output;
  checkOutputPath(out);
  const bool exr = out.extension() == ".exr";
  if (args.unit.given() && !exr)
    throw InputError(out.string(), "a --tile/--crop part is written as .exr (float, exact)");
  RenderSettings settings = args.settings;
  settings.aovs = settings.aovs && exr;
  if (settings.width > 0 && settings.height > 0) {
    checkImageMemory(settings.width, settings.height, settings.aovs, exr);
    // A bad --tile/--crop fails before the scene loads when the size is known already.
    resolveWorkUnit(args.unit, settings.width, settings.height, settings.tileSize);
  }
  const std::filesystem::path scenePath =
      args.scene.empty() ? defaultScenePath() : std::filesystem::path(args.scene);
  const auto loadStart = std::chrono::steady_clock::now();
  const Scene scene = loadScene(scenePath);
  const double loadSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart).count();
  printLoadWarnings(scene);
  applyRenderHints(scene.render, args.given, settings);
  // With a time limit and no --spp the passes go on until the limit, whatever the scene suggests.
  if (args.timeLimited && !args.sppGiven) settings.spp = kMaxSamplesPerPixel;
  const int width = settings.width > 0 ? settings.width : scene.camera.width;
  const int height = settings.height > 0 ? settings.height : scene.camera.height;
  checkImageMemory(width, height, settings.aovs, exr);
  settings.crop = resolveWorkUnit(args.unit, width, height, settings.tileSize);
  const SceneGeometry geometry(scene, args.accel.options(args.settings.threads));
  if (args.timeLimited) return runTimed(args, scene, loadSeconds, geometry, settings, interrupt);

  FinishedTiles tiles;
  Progress progress;
  RenderControl control;
  control.cancel = &interrupt.flag();
  control.tileDone = [&tiles](const TileRect& rect) { tiles.add(rect); };
  control.progress = [&progress](int done, int total, std::uint64_t rays) {
    progress.update(done, total, rays);
  };
  interrupt.renderStarts();
  RenderResult result = render(scene, geometry, settings, control);
  progress.finish();
  if (result.cancelled) return finishInterrupted(args, result, tiles, settings.crop);
  {
    const AbortCleanup cleanup(out);
    writeRenderOutput(out, result.image, settings.crop);
  }

  const int threads = settings.threads > 0 ? settings.threads
                                           : static_cast<int>(std::thread::hardware_concurrency());
  printSummary(scene, loadSeconds, geometry, result, threads, settings, out.string());
  // A Ctrl-C that came after the last tile did not stop the (complete) image from being written.
  return interrupt.interrupted() ? kInterruptedExitCode : 0;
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
  addWorkUnitOptions(*cmd, args->unit);
  cmd->add_flag("--save-partial", args->savePartial,
                "On Ctrl-C, write the finished tiles (the rest black) instead of nothing");
  CLI::Option* timeLimit = cmd->add_option(
      "--time-limit", args->timeLimit,
      "Trace progressive passes for this many seconds (from the first pass), or until --spp; "
      "without --spp, until the limit. The image holds the finished passes");
  cmd->callback([args, cmd, timeLimit] {
    args->timeLimited = timeLimit->count() > 0;
    args->sppGiven = cmd->get_option("--spp")->count() > 0;
    args->given = givenSettings(*cmd);
    // main() knows only exit codes 0, 1 and 2; an interrupted render ends here with 130.
    if (const int code = runRender(*args); code != 0) std::exit(code);
  });
}

}  // namespace kdtrace::cli
