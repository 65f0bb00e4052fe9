// Speed against exactness, one row per intersection variant on the Stanford bunny: kd-tree with
// the watertight test, kd-tree with Möller–Trumbore, brute force, and Embree 3 in robust and fast
// mode (when KDTRACE_HAVE_EMBREE). Each row traces the same rays aimed exactly at shared edges and
// vertices (tests/oracle/edge_rays.h, which the oracle tests confirm with CGAL) and reports
//   Mrays/s      wall-clock throughput on those rays, one thread;
//   leaks/M      per million rays, answers that miss or land beyond the exactly known target
//                (the first hit can only be at or before it);
//   tErrMax/Mean relative t error against the exact target t = 1/(p + q), over rays whose answer
//                is the target (not occluded before it).
// Run: build/<dir>/bin/kdtrace_bench --benchmark_filter=Variant (docs/exactness.md).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>

#include "../tests/oracle/edge_rays.h"
#include "kdtrace/accelerator.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "kdtree/kdtree.h"
#ifdef KDTRACE_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace kdtrace::bench {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

const std::filesystem::path kBunnyPath =
    std::filesystem::path(KDTRACE_ASSETS_DIR) / "meshes" / "stanford-bunny.obj";

std::vector<kdt::Triangle> bunnyTriangles() {
  return sceneTriangles(loadScene(kBunnyPath, {.keepDegenerate = true}));
}

/// The facing test in double with a margin: without CGAL only clearly facing origins are kept.
bool facesClearly(const kdt::Triangle& t, kdt::Vec3 org) {
  auto d = [](kdt::Vec3 v) { return std::array<double, 3>{v.x, v.y, v.z}; };
  const auto a = d(t.v0), b = d(t.v1), c = d(t.v2), o = d(org);
  const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
  const double w[3] = {o[0] - a[0], o[1] - a[1], o[2] - a[2]};
  const double dot = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
  const double scale = std::sqrt((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) *
                                 (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  return dot > 1e-6 * scale;
}

struct Fixture {
  std::vector<kdt::Triangle> tris;
  std::vector<oracle::AimedRay> aimed;
};

const Fixture& fixture() {
  static std::once_flag once;
  static Fixture f;
  std::call_once(once, [] {
    f.tris = bunnyTriangles();
    oracle::AimedRayMaker maker(f.tris, 91);
    for (std::size_t draws = 0; f.aimed.size() < 100000 && draws < 5000000; ++draws)
      if (auto a = maker.next(f.aimed.size() % 2 == 1, facesClearly)) f.aimed.push_back(*a);
  });
  return f;
}

using Query = std::function<kdt::Hit(const kdt::Ray&)>;

#ifdef KDTRACE_HAVE_EMBREE
/// Embree 3 over the same triangles, with or without RTC_SCENE_FLAG_ROBUST.
class Embree {
 public:
  Embree(const std::vector<kdt::Triangle>& tris, bool robust) {
    device_ = rtcNewDevice("threads=1");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * tris.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris.size()));
    for (std::size_t i = 0; i < tris.size(); ++i) {
      const kdt::Vec3 p[3] = {tris[i].v0, tris[i].v1, tris[i].v2};
      for (unsigned k = 0; k < 3; ++k) {
        v[9 * i + 3 * k] = p[k].x, v[9 * i + 3 * k + 1] = p[k].y, v[9 * i + 3 * k + 2] = p[k].z;
        idx[3 * i + k] = unsigned(3 * i + k);
      }
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }
  ~Embree() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  Embree(const Embree&) = delete;
  Embree& operator=(const Embree&) = delete;

  kdt::Hit intersect(const kdt::Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = ray.org.x, rh.ray.org_y = ray.org.y, rh.ray.org_z = ray.org.z;
    rh.ray.dir_x = ray.dir.x, rh.ray.dir_y = ray.dir.y, rh.ray.dir_z = ray.dir.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = kInf;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    kdt::Hit hit;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
      hit = {rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.primID};
    return hit;
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};
#endif

/// Traces the first `count` aimed rays with `query` and reports the row's four figures.
void run(benchmark::State& state, const Query& query, std::size_t count) {
  const Fixture& f = fixture();
  count = std::min(count, f.aimed.size());
  std::size_t leaks = 0, atTarget = 0;
  double maxErr = 0.0, sumErr = 0.0;
  for (auto _ : state) {
    leaks = atTarget = 0;
    maxErr = sumErr = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      const oracle::AimedRay& a = f.aimed[i];
      const kdt::Hit h = query(a.ray);
      const double rel = h.valid() ? (double(h.t) - a.tTarget) / a.tTarget : 1.0;
      if (!h.valid() || rel > 1e-5) ++leaks;
      if (h.valid() && std::fabs(rel) <= 1e-3) {
        ++atTarget;
        maxErr = std::max(maxErr, std::fabs(rel));
        sumErr += std::fabs(rel);
      }
    }
  }
  state.counters["Mrays/s"] = benchmark::Counter(double(count) * double(state.iterations()) * 1e-6,
                                                 benchmark::Counter::kIsRate);
  state.counters["rays"] = double(count);
  state.counters["leaks/M"] = 1e6 * double(leaks) / double(count);
  state.counters["tErrMax"] = maxErr;
  state.counters["tErrMean"] = atTarget ? sumErr / double(atTarget) : 0.0;
}

bool assets(benchmark::State& state) {
  if (std::filesystem::exists(kBunnyPath)) return true;
  state.SkipWithError(("missing asset " + kBunnyPath.string()).c_str());
  return false;
}

void BM_VariantKdTree(benchmark::State& state, kdt::TriangleTest test) {
  if (!assets(state)) return;
  kdt::Config config;
  config.triangleTest = test;
  const kdt::KdTree tree(fixture().tris, config);
  run(
      state, [&](const kdt::Ray& r) { return tree.intersect(r, 0.0f, kInf); }, 100000);
}

void BM_VariantBruteForce(benchmark::State& state) {
  if (!assets(state)) return;
  const auto accel = makeAccelerator(fixture().tris, {.kind = AcceleratorKind::BruteForce});
  run(
      state, [&](const kdt::Ray& r) { return accel->intersect(r, 0.0f, kInf); }, 2000);
}

BENCHMARK_CAPTURE(BM_VariantKdTree, Watertight, kdt::TriangleTest::Watertight)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_VariantKdTree, MollerTrumbore, kdt::TriangleTest::MollerTrumbore)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_VariantBruteForce)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

#ifdef KDTRACE_HAVE_EMBREE
void BM_VariantEmbree(benchmark::State& state, bool robust) {
  if (!assets(state)) return;
  const Embree embree(fixture().tris, robust);
  run(
      state, [&](const kdt::Ray& r) { return embree.intersect(r); }, 100000);
}
BENCHMARK_CAPTURE(BM_VariantEmbree, Robust, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_VariantEmbree, Fast, false)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace
}  // namespace kdtrace::bench
