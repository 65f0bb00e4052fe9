// Build and traversal of the kd-tree on the Stanford bunny and on a grid of 15 bunnies (~1.04M
// triangles), against Embree 3 on the same rays when KDTRACE_HAVE_EMBREE is set. Each traces one
// ray per call (kdtree, embree) and streams of rays per call (kdtree_stream, embree_stream).
// Traversal figures are Mrays/s of wall-clock time (UseRealTime), with the rays split evenly among
// the benchmark's threads. Run: build/<dir>/bin/kdtrace_bench --benchmark_filter=...
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>

#include "bench_rays.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "kdtree/kdtree.h"
#ifdef KDTRACE_HAVE_EMBREE
#include "embree_yardstick.h"
#endif

namespace kdtrace::bench {
namespace {

const std::filesystem::path kBunny =
    std::filesystem::path(KDTRACE_ASSETS_DIR) / "meshes" / "stanford-bunny.obj";

std::vector<kdt::Triangle> loadTriangles(const std::filesystem::path& path) {
  return sceneTriangles(loadScene(path, {.keepDegenerate = true}));
}

/// 15 copies of the bunny on a 5 × 3 grid, 10% apart.
std::vector<kdt::Triangle> bunnyGrid(const std::vector<kdt::Triangle>& bunny) {
  kdt::Aabb box;
  for (const kdt::Triangle& t : bunny) box.extend(t.bounds());
  const kdt::Vec3 step = box.extent() * 1.1f;
  std::vector<kdt::Triangle> tris;
  tris.reserve(15 * bunny.size());
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) {
      const kdt::Vec3 offset{i * step.x, j * step.y, 0.0f};
      for (const kdt::Triangle& t : bunny)
        tris.push_back({t.v0 + offset, t.v1 + offset, t.v2 + offset});
    }
  return tris;
}

/// The default Config, except where the environment overrides the build's binning or its cost
/// ratio, so that their effect on build time, SAH cost and tracing can be measured without a
/// rebuild: KDT_BINNED_ABOVE (Config::binnedAbove), KDT_BINS (Config::bins) and
/// KDT_TRAVERSAL_COST (Config::traversalCost, against an intersection cost of 1).
kdt::Config benchConfig() {
  kdt::Config config;
  if (const char* e = std::getenv("KDT_TRAVERSAL_COST")) config.traversalCost = std::stof(e);
  if (const char* e = std::getenv("KDT_BINNED_ABOVE")) config.binnedAbove = std::stoul(e);
  if (const char* e = std::getenv("KDT_BINS")) config.bins = std::stoi(e);
  return config;
}

enum class SceneId { Bunny, BunnyGrid };
enum class RayKind { Primary, Random, Shadow };

/// Scenes, trees and rays are made once, on first use, and kept for every later benchmark.
struct Fixture {
  std::vector<kdt::Triangle> tris;
  std::unique_ptr<kdt::KdTree> tree;
  std::map<RayKind, std::vector<RayQuery>> rays;
#ifdef KDTRACE_HAVE_EMBREE
  std::unique_ptr<EmbreeYardstick> embree;
#endif
};

std::mutex gMutex;
std::map<SceneId, std::vector<kdt::Triangle>> gScenes;
std::map<SceneId, Fixture> gFixtures;

const std::vector<kdt::Triangle>& sceneTriangles(SceneId id) {
  std::lock_guard lock(gMutex);
  auto it = gScenes.find(id);
  if (it != gScenes.end()) return it->second;
  std::vector<kdt::Triangle> bunny = loadTriangles(kBunny);
  gScenes[SceneId::BunnyGrid] = bunnyGrid(bunny);
  gScenes[SceneId::Bunny] = std::move(bunny);
  return gScenes[id];
}

Fixture& fixture(SceneId id, bool embree) {
  const std::vector<kdt::Triangle>& tris = sceneTriangles(id);
  std::lock_guard lock(gMutex);
  Fixture& f = gFixtures[id];
  if (!f.tree) {
    f.tree = std::make_unique<kdt::KdTree>(tris, benchConfig());
    const kdt::Aabb& box = f.tree->bounds();
    f.rays[RayKind::Primary] = primaryRays(box, 1024, 1024);
    f.rays[RayKind::Random] = randomRays(box, 1 << 20, 7);
    f.rays[RayKind::Shadow] = shadowRays(box, 1 << 20, 8);
  }
#ifdef KDTRACE_HAVE_EMBREE
  if (embree && !f.embree) f.embree = std::make_unique<EmbreeYardstick>(tris, 0);
#else
  (void)embree;
#endif
  return f;
}

bool assetsPresent(benchmark::State& state) {
  if (std::filesystem::exists(kBunny)) return true;
  state.SkipWithError(("missing asset " + kBunny.string()).c_str());
  return false;
}

/// Who answers the queries: the kd-tree or Embree, one ray per call or a stream of them per call
/// (KdTree's queries of many rays; Embree's rtcIntersect1M and rtcOccluded1M).
enum class Tracer { KdTree, KdTreeStream, Embree, EmbreeStream };

bool isEmbree(Tracer t) {
  return t == Tracer::Embree || t == Tracer::EmbreeStream;
}

/// Rays per stream call.
constexpr std::size_t kStreamChunk = 4096;

/// Hits among rays[begin, end), one query per call.
template <typename Accel>
std::size_t traceOneByOne(const Accel& accel, const std::vector<RayQuery>& rays, bool shadow,
                          std::size_t begin, std::size_t end) {
  std::size_t n = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const RayQuery& q = rays[i];
    n += shadow ? accel.occluded(q.ray, q.tMin, q.tMax)
                : accel.intersect(q.ray, q.tMin, q.tMax).valid();
  }
  return n;
}

/// The same in streams of kStreamChunk rays.
template <typename Accel>
std::size_t traceStreams(const Accel& accel, const std::vector<RayQuery>& rays, bool shadow,
                         std::size_t begin, std::size_t end) {
  std::vector<kdt::Hit> hits(shadow ? 0 : kStreamChunk);
  std::vector<std::uint8_t> blocked(shadow ? kStreamChunk : 0);
  std::size_t n = 0;
  for (std::size_t at = begin; at < end; at += kStreamChunk) {
    const std::size_t count = std::min(kStreamChunk, end - at);
    const std::span<const RayQuery> queries(rays.data() + at, count);
    if (shadow) {
      accel.occluded(queries, std::span(blocked.data(), count));
      for (std::size_t i = 0; i < count; ++i) n += blocked[i];
    } else {
      accel.intersect(queries, std::span(hits.data(), count));
      for (std::size_t i = 0; i < count; ++i) n += hits[i].valid();
    }
  }
  return n;
}

/// Traces every ray of `rays` once, split among `threads` threads; returns the number of hits.
std::size_t traceAll(const Fixture& f, Tracer tracer, const std::vector<RayQuery>& rays,
                     bool shadow, int threads) {
  std::vector<std::size_t> hits(threads, 0);
  auto work = [&](int t) {
    const std::size_t begin = rays.size() * t / threads, end = rays.size() * (t + 1) / threads;
    switch (tracer) {
      case Tracer::KdTree:
        hits[t] = traceOneByOne(*f.tree, rays, shadow, begin, end);
        break;
      case Tracer::KdTreeStream:
        hits[t] = traceStreams(*f.tree, rays, shadow, begin, end);
        break;
#ifdef KDTRACE_HAVE_EMBREE
      case Tracer::Embree:
        hits[t] = traceOneByOne(*f.embree, rays, shadow, begin, end);
        break;
      case Tracer::EmbreeStream:
        hits[t] = traceStreams(*f.embree, rays, shadow, begin, end);
        break;
#else
      default:
        break;
#endif
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& th : pool) th.join();
  std::size_t total = 0;
  for (std::size_t h : hits) total += h;
  return total;
}

void traceBenchmark(benchmark::State& state, SceneId scene, RayKind kind, Tracer tracer) {
  if (!assetsPresent(state)) return;
  Fixture& f = fixture(scene, isEmbree(tracer));
  const std::vector<RayQuery>& rays = f.rays.at(kind);
  const int threads = static_cast<int>(state.range(0));
  const bool shadow = kind == RayKind::Shadow;
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = traceAll(f, tracer, rays, shadow, threads);
    benchmark::DoNotOptimize(hits);
  }
  state.counters["Mrays/s"] = benchmark::Counter(double(rays.size()) * state.iterations() * 1e-6,
                                                 benchmark::Counter::kIsRate);
  state.counters["hit%"] = 100.0 * double(hits) / double(rays.size());
  if (!isEmbree(tracer)) state.counters["SAH"] = f.tree->stats().sahCost;
}

/// Build of the first `range(0)` triangles of the bunny grid on `range(1)` threads.
void buildBenchmark(benchmark::State& state, bool embree) {
  if (!assetsPresent(state)) return;
  const std::vector<kdt::Triangle>& grid = sceneTriangles(SceneId::BunnyGrid);
  const std::size_t n = std::min<std::size_t>(state.range(0), grid.size());
  const std::vector<kdt::Triangle> tris(grid.begin(), grid.begin() + n);
  const int threads = static_cast<int>(state.range(1));
  double seconds = 0.0;
  for (auto _ : state) {
#ifdef KDTRACE_HAVE_EMBREE
    if (embree) {
      EmbreeYardstick e(tris, threads);
      seconds = e.buildSeconds();
      state.SetIterationTime(seconds);
      continue;
    }
#endif
    kdt::Config config = benchConfig();
    config.threads = threads;
    const kdt::KdTree tree(tris, config);
    seconds = tree.stats().buildSeconds;
    state.SetIterationTime(seconds);
    const kdt::Stats& s = tree.stats();
    state.counters["bytes/tri"] = double(s.bytes) / double(n);
    state.counters["peakMB"] = double(s.peakBuildBytes) / 1e6;
    state.counters["SAH"] = s.sahCost;
    state.counters["refs/tri"] = double(s.indices) / double(n);
  }
  state.counters["tris"] = double(n);
  state.counters["ns/tri"] = seconds * 1e9 / double(n);
}

void registerAll() {
  const std::pair<SceneId, const char*> scenes[] = {{SceneId::Bunny, "bunny"},
                                                    {SceneId::BunnyGrid, "bunny15"}};
  const std::pair<RayKind, const char*> kinds[] = {
      {RayKind::Primary, "primary"}, {RayKind::Random, "random"}, {RayKind::Shadow, "shadow"}};
  std::vector<std::pair<Tracer, const char*>> tracers = {{Tracer::KdTree, "kdtree"},
                                                         {Tracer::KdTreeStream, "kdtree_stream"}};
#ifdef KDTRACE_HAVE_EMBREE
  tracers.push_back({Tracer::Embree, "embree"});
  tracers.push_back({Tracer::EmbreeStream, "embree_stream"});
#endif
  for (auto [tracer, name] : tracers) {
    if (tracer == Tracer::KdTree || tracer == Tracer::Embree)
      benchmark::RegisterBenchmark(
          (std::string("Build/") + name).c_str(),
          [embree = isEmbree(tracer)](benchmark::State& s) { buildBenchmark(s, embree); })
          ->ArgsProduct({{10000, 30000, 100000, 300000, 1 << 20}, {1, 2}})
          ->UseManualTime()
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    for (auto [scene, sceneName] : scenes)
      for (auto [kind, kindName] : kinds)
        benchmark::RegisterBenchmark(
            (std::string("Trace/") + name + "/" + sceneName + "/" + kindName).c_str(),
            [=](benchmark::State& s) { traceBenchmark(s, scene, kind, tracer); })
            ->Arg(1)
            ->Arg(2)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace kdtrace::bench

int main(int argc, char** argv) {
  kdtrace::bench::registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
