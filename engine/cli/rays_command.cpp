// `kdtrace rays`: traces a binary ray file against a mesh, for comparisons with other tracers.
#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "kdtrace/error.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "load_warnings.h"
#include "scene_options.h"

namespace kdtrace::cli {
namespace {

static_assert(std::endian::native == std::endian::little, "ray files are little-endian");

struct RayRecord {
  float ox, oy, oz, dx, dy, dz, tMin, tMax;
};
struct HitRecord {
  float t, u, v;
  std::uint32_t id;
};
static_assert(sizeof(RayRecord) == 32 && sizeof(HitRecord) == 16);

struct RaysArgs {
  std::string mesh, in, out;
  bool occluded = false;
  int threads = 0;
  AcceleratorChoice accel;
};

std::vector<RayRecord> readRays(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw InputError(path, "cannot open ray file");
  const std::streamoff size = f.tellg();
  if (size % std::streamoff(sizeof(RayRecord)) != 0)
    throw InputError(path, "size " + std::to_string(size) +
                               " is not a multiple of 32 bytes (8 float32 per ray)");
  std::vector<RayRecord> rays(static_cast<std::size_t>(size) / sizeof(RayRecord));
  f.seekg(0);
  if (!f.read(reinterpret_cast<char*>(rays.data()), size)) throw InputError(path, "read failed");
  return rays;
}

void writeAtomically(const std::string& path, const void* data, std::size_t bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f || !f.write(static_cast<const char*>(data), std::streamsize(bytes)) || !f.flush()) {
      std::remove(tmp.c_str());
      throw InputError(path, "cannot write output");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path, "cannot rename the temporary output into place");
  }
}

/// Runs body(begin, end) over [0, n) on `threads` threads, in chunks taken from a shared counter.
template <typename Body>
void parallelForChunks(std::size_t n, int threads, Body body) {
  constexpr std::size_t kChunk = 4096;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t begin; (begin = next.fetch_add(kChunk)) < n;)
      body(begin, std::min(n, begin + kChunk));
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

int runRays(const RaysArgs& args) {
  const int threads =
      args.threads > 0 ? args.threads : static_cast<int>(std::thread::hardware_concurrency());
  const std::vector<RayRecord> rays = readRays(args.in);
  LoadOptions load;
  load.keepDegenerate = true;  // ids must be the file's triangle order
  const Scene scene = loadScene(args.mesh, load);
  printLoadWarnings(scene);
  // The ray file's origins are world coordinates.
  const SceneGeometry geometry(scene, args.accel.options(threads), Coordinates::World);
  const Accelerator& accel = geometry.accelerator();

  std::vector<kdt::RayQuery> queries(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayRecord& r = rays[i];
    queries[i] = {{{r.ox, r.oy, r.oz}, {r.dx, r.dy, r.dz}}, r.tMin, r.tMax};
  }
  // A file of rays is traced as streams: the kd-tree traces several rays of a stream in turn,
  // with the same answers as one at a time.
  std::vector<kdt::Hit> found(args.occluded ? 0 : rays.size());
  std::vector<std::uint8_t> blocked(args.occluded ? rays.size() : 0);
  const auto start = std::chrono::steady_clock::now();
  parallelForChunks(rays.size(), threads, [&](std::size_t begin, std::size_t end) {
    const std::span<const kdt::RayQuery> part(queries.data() + begin, end - begin);
    if (args.occluded)
      accel.occludedAll(part, std::span(blocked.data() + begin, end - begin));
    else
      accel.intersectAll(part, std::span(found.data() + begin, end - begin));
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<HitRecord> hits(found.size());
  for (std::size_t i = 0; i < found.size(); ++i)
    hits[i] = {found[i].t, found[i].u, found[i].v, found[i].prim};

  if (args.occluded)
    writeAtomically(args.out, blocked.data(), blocked.size());
  else
    writeAtomically(args.out, hits.data(), hits.size() * sizeof(HitRecord));
  std::printf("triangles: %zu\nbuild: %.3f s\nrays: %zu on %d threads in %.3f s\n%.2f Mrays/s\n",
              geometry.triangleCount(), accel.buildSeconds(), rays.size(), threads, seconds,
              seconds > 0 ? double(rays.size()) / seconds * 1e-6 : 0.0);
  return 0;
}

}  // namespace

void addRaysCommand(CLI::App& app) {
  auto args = std::make_shared<RaysArgs>();
  CLI::App* cmd = app.add_subcommand(
      "rays", "Trace a binary ray file (8 float32 per ray: org, dir, tmin, tmax) against a mesh");
  cmd->add_option("mesh", args->mesh, "Mesh or scene file")->required();
  cmd->add_option("--in", args->in, "Input ray file")->required();
  cmd->add_option("--out", args->out,
                  "Output: per ray float32 t, u, v and uint32 triangle id (miss: t = inf, id = "
                  "0xFFFFFFFF); with --occluded one byte 0/1 per ray")
      ->required();
  cmd->add_flag("--occluded", args->occluded, "Any-hit queries instead of closest hits");
  cmd->add_option("--threads", args->threads, "Threads (0: all cores)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  addAcceleratorOptions(*cmd, args->accel);
  cmd->callback([args] { runRays(*args); });
}

}  // namespace kdtrace::cli
