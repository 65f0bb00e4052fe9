// Embree 3 as an Accelerator, a yardstick for whole renders (`--accel embree`): the only file of
// ours that includes Embree. Robust mode and build quality HIGH, as in bench/embree_yardstick.cpp;
// the stream calls go through rtcIntersect1M / rtcOccluded1M ("Ray Stream Queries", Embree 3 API
// reference). Without Embree found at configure time the kind is refused.
#include "geometry/embree_accelerator.h"

#include "kdtrace/error.h"

#ifdef KDTRACE_HAVE_EMBREE
#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#endif

namespace kdtrace {

#ifdef KDTRACE_HAVE_EMBREE
namespace {

RTCRay toEmbree(const kdt::Ray& ray, float tMin, float tMax) {
  RTCRay r;
  r.org_x = ray.org.x, r.org_y = ray.org.y, r.org_z = ray.org.z;
  r.dir_x = ray.dir.x, r.dir_y = ray.dir.y, r.dir_z = ray.dir.z;
  r.tnear = tMin;
  r.tfar = tMax;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

RTCRayHit toEmbreeRayHit(const kdt::Ray& ray, float tMin, float tMax) {
  RTCRayHit rh;
  rh.ray = toEmbree(ray, tMin, tMax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

/// Embree's (u, v) weigh v1 and v2 as the kd-tree's do: p = (1 − u − v)·v0 + u·v1 + v·v2.
kdt::Hit fromEmbree(const RTCRayHit& rh) {
  kdt::Hit hit;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
    hit = {rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.primID};
  return hit;
}

/// rtcOccluded sets tfar to −inf when something blocks the ray.
bool blocked(const RTCRay& r) {
  return r.tfar == -std::numeric_limits<float>::infinity();
}

/// Rays per stream call; the buffers live on the stack of the calling thread.
constexpr std::size_t kChunk = 256;

class EmbreeAccelerator final : public Accelerator {
 public:
  EmbreeAccelerator(const std::vector<kdt::Triangle>& triangles, int threads);
  ~EmbreeAccelerator() override {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
  }
  EmbreeAccelerator(const EmbreeAccelerator&) = delete;
  EmbreeAccelerator& operator=(const EmbreeAccelerator&) = delete;

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh = toEmbreeRayHit(ray, tMin, tMax);
    rtcIntersect1(scene_, &context, &rh);
    return fromEmbree(rh);
  }
  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = toEmbree(ray, tMin, tMax);
    rtcOccluded1(scene_, &context, &r);
    return blocked(r);
  }
  void intersectAll(std::span<const kdt::RayQuery> queries,
                    std::span<kdt::Hit> hits) const override;
  void occludedAll(std::span<const kdt::RayQuery> queries,
                   std::span<std::uint8_t> occluded) const override;
  std::string name() const override { return "embree"; }
  double buildSeconds() const override { return buildSeconds_; }
  std::vector<std::pair<std::string, std::string>> statistics() const override {
    return {{"triangles", std::to_string(triangles_)},
            {"version", RTC_VERSION_STRING},
            {"build time (s)", std::to_string(buildSeconds_)}};
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::size_t triangles_ = 0;
  double buildSeconds_ = 0.0;
};

EmbreeAccelerator::EmbreeAccelerator(const std::vector<kdt::Triangle>& triangles, int threads)
    : triangles_(triangles.size()) {
  const std::string config = "threads=" + std::to_string(std::max(0, threads));
  device_ = rtcNewDevice(config.c_str());
  if (!device_) throw std::runtime_error("Embree: rtcNewDevice failed with \"" + config + "\"");
  const auto start = std::chrono::steady_clock::now();
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * triangles.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
  if (!vertices || !indices) throw std::runtime_error("Embree: geometry buffers not allocated");
  static_assert(sizeof(kdt::Triangle) == 9 * sizeof(float), "three packed vertices");
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    std::memcpy(vertices + 9 * i, &triangles[i], 9 * sizeof(float));
    for (unsigned k = 0; k < 3; ++k) indices[3 * i + k] = unsigned(3 * i + k);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene_);
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void EmbreeAccelerator::intersectAll(std::span<const kdt::RayQuery> queries,
                                     std::span<kdt::Hit> hits) const {
  if (queries.size() != hits.size()) throw std::invalid_argument("intersectAll: sizes differ");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit buffer[kChunk];
  for (std::size_t begin = 0; begin < queries.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, queries.size() - begin);
    for (std::size_t i = 0; i < n; ++i) {
      const kdt::RayQuery& q = queries[begin + i];
      buffer[i] = toEmbreeRayHit(q.ray, q.tMin, q.tMax);
    }
    rtcIntersect1M(scene_, &context, buffer, unsigned(n), sizeof(RTCRayHit));
    for (std::size_t i = 0; i < n; ++i) hits[begin + i] = fromEmbree(buffer[i]);
  }
}

void EmbreeAccelerator::occludedAll(std::span<const kdt::RayQuery> queries,
                                    std::span<std::uint8_t> occluded) const {
  if (queries.size() != occluded.size()) throw std::invalid_argument("occludedAll: sizes differ");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay buffer[kChunk];
  for (std::size_t begin = 0; begin < queries.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, queries.size() - begin);
    for (std::size_t i = 0; i < n; ++i) {
      const kdt::RayQuery& q = queries[begin + i];
      buffer[i] = toEmbree(q.ray, q.tMin, q.tMax);
    }
    rtcOccluded1M(scene_, &context, buffer, unsigned(n), sizeof(RTCRay));
    for (std::size_t i = 0; i < n; ++i) occluded[begin + i] = blocked(buffer[i]);
  }
}

}  // namespace

bool embreeAvailable() {
  return true;
}

std::unique_ptr<Accelerator> makeEmbreeAccelerator(const std::vector<kdt::Triangle>& triangles,
                                                   int threads) {
  return std::make_unique<EmbreeAccelerator>(triangles, threads);
}

#else

bool embreeAvailable() {
  return false;
}

std::unique_ptr<Accelerator> makeEmbreeAccelerator(const std::vector<kdt::Triangle>&, int) {
  throw InputError("--accel",
                   "embree: this kdtrace was built without Embree 3 (install "
                   "libembree-dev and configure again); use kdtree or brute");
}

#endif

}  // namespace kdtrace
