// kdtrace-mpi: `mpirun -n K kdtrace-mpi render [scene] -o out.png ...` renders one image on K
// ranks (docs/cluster.md). Every rank loads the scene and builds its own kd-tree; a rank that
// cannot (bad input) makes every rank exit 2 after one collective check, so no rank waits forever.
#include <mpi.h>
#include <sched.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "../scene_options.h"
#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_loader.h"
#include "tile_farm.h"

namespace {

using namespace kdtrace;

struct MpiRenderArgs {
  std::string scene;
  std::string output = "kdtrace.png";
  RenderSettings settings;
  cli::AcceleratorChoice accel;
  GivenSettings given;  ///< what the scene's render hints must not override
};

/// What a rank loaded; empty when it failed (and said why on stderr).
struct Loaded {
  Scene scene;
  std::optional<SceneGeometry> geometry;
};

void checkOutput(const std::filesystem::path& out) {
  if (out.extension() != ".png" && out.extension() != ".exr")
    throw InputError(out.string(), "output must end in .png or .exr");
  const std::filesystem::path dir = out.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(out.string(), "folder '" + dir.string() + "' does not exist");
}

/// Returns false (after printing the reason) when this rank cannot take part.
bool load(const MpiRenderArgs& args, int rank, Loaded& loaded) {
  try {
    if (rank == 0) checkOutput(args.output);
    loaded.scene =
        loadScene(args.scene.empty() ? defaultScenePath() : std::filesystem::path(args.scene));
    loaded.geometry.emplace(loaded.scene, args.accel.options(args.settings.threads));
    return true;
  } catch (const InputError& e) {
    std::fprintf(stderr, "kdtrace-mpi: error on rank %d: %s\n", rank, e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kdtrace-mpi: internal error on rank %d: %s\n", rank, e.what());
  }
  return false;
}

void printSummary(const Loaded& loaded, const cli::FarmResult& r, const RenderSettings& s,
                  int ranks, const std::string& output) {
  const int threads = s.threads;  // rank 0's, resolved by threadsForRank()
  std::fprintf(stderr,
               "scene:     %s\n"
               "triangles: %zu\n"
               "render:    %dx%d, %.3f s on %d ranks x %d threads, %d bands, %.2f Mrays/s\n"
               "rays:      %llu primary, %llu shadow, %llu reflection, %llu refraction\n",
               loaded.scene.source.string().c_str(), loaded.geometry->triangleCount(), s.width,
               s.height, r.seconds, ranks, threads, r.units,
               r.seconds > 0 ? double(r.rays.total()) / r.seconds * 1e-6 : 0.0,
               static_cast<unsigned long long>(r.rays.primary),
               static_cast<unsigned long long>(r.rays.shadow),
               static_cast<unsigned long long>(r.rays.reflection),
               static_cast<unsigned long long>(r.rays.refraction));
  std::printf("wrote %s\n", output.c_str());
}

/// mpirun binds each rank to a core or socket by default: "all cores" must mean the cores this
/// rank may run on, and more threads than those only share them.
int threadsForRank(int requested, int rank) {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int usable = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
  if (requested == 0) return usable > 0 ? usable : int(std::thread::hardware_concurrency());
  if (usable > 0 && requested > usable)
    std::fprintf(stderr,
                 "kdtrace-mpi: warning: rank %d runs %d threads on the %d core(s) it is bound to "
                 "(mpirun --bind-to none, or --map-by ...:PE=%d)\n",
                 rank, requested, usable, requested);
  return requested;
}

/// Collective. Returns the process exit code.
int runRender(const MpiRenderArgs& args) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MpiRenderArgs rankArgs = args;
  rankArgs.settings.threads = threadsForRank(args.settings.threads, rank);
  Loaded loaded;
  int ok = load(rankArgs, rank, loaded) ? 1 : 0, allOk = 0;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!allOk) {
    if (rank == 0)
      std::fprintf(stderr, "kdtrace-mpi: a rank could not load the scene (see above); stopping\n");
    return 2;
  }
  RenderSettings settings = rankArgs.settings;
  applyRenderHints(loaded.scene.render, args.given, settings);
  if (settings.width == 0) settings.width = loaded.scene.camera.width;
  if (settings.height == 0) settings.height = loaded.scene.camera.height;
  const cli::FarmResult result =
      cli::renderFarm(loaded.scene, *loaded.geometry, settings, MPI_COMM_WORLD);
  if (rank != 0) return 0;
  writeImage(args.output, result.image);
  printSummary(loaded, result, settings, ranks, args.output);
  return 0;
}

int parseAndRun(int argc, char** argv) {
  CLI::App app{"kdtrace-mpi: the kdtrace renderer over MPI ranks (run it under mpirun)"};
  app.require_subcommand(1);
  auto args = std::make_shared<MpiRenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Ray trace a scene on every rank of the job");
  cmd->add_option("scene", args->scene, "Scene file; default: scenes/default.json");
  cmd->add_option("-o,--output", args->output, "Output image, written by rank 0 (.png or .exr)")
      ->capture_default_str();
  cli::addRenderSettingsOptions(*cmd, args->settings);
  cli::addAcceleratorOptions(*cmd, args->accel);
  try {
    app.parse(argc, argv);
    args->given = cli::givenSettings(*cmd);
  } catch (const CLI::ParseError& e) {
    // Every rank parses the same arguments; only rank 0 reports.
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    std::ostream quiet(nullptr);
    const int code = rank == 0 ? app.exit(e) : app.exit(e, quiet, quiet);
    return code == 0 ? 0 : 2;
  }
  return runRender(*args);
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  // Only the main thread of a rank calls MPI; render threads never do.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int code = 1;
  try {
    code = parseAndRun(argc, argv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "kdtrace-mpi: error: %s\n", e.what());
    code = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kdtrace-mpi: internal error: %s\n", e.what());
  }
  MPI_Finalize();
  return code;
}
