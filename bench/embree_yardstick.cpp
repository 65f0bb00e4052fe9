#ifdef KDTRACE_HAVE_EMBREE
#include "embree_yardstick.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace kdtrace::bench {

struct EmbreeYardstick::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

EmbreeYardstick::EmbreeYardstick(const std::vector<kdt::Triangle>& triangles, int threads)
    : impl_(std::make_unique<Impl>()) {
  std::string config = "threads=" + std::to_string(threads);
  // KDT_EMBREE_CONFIG is appended to Embree's device configuration, so that Embree can be measured
  // restricted to the kd-tree's own 4-wide instructions ("isa=sse4.2") without a rebuild.
  const char* extra = std::getenv("KDT_EMBREE_CONFIG");
  if (extra && *extra) config += std::string(",") + extra;
  impl_->device = rtcNewDevice(config.c_str());
  if (!impl_->device)
    throw std::runtime_error("Embree: rtcNewDevice failed with \"" + config + "\"");
  const auto start = std::chrono::steady_clock::now();
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * triangles.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    std::memcpy(vertices + 9 * i, &triangles[i], 9 * sizeof(float));
    for (unsigned k = 0; k < 3; ++k) indices[3 * i + k] = unsigned(3 * i + k);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EmbreeYardstick::~EmbreeYardstick() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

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

kdt::Hit fromEmbree(const RTCRayHit& rh) {
  kdt::Hit hit;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
    hit = {rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.primID};
  return hit;
}

bool blocked(const RTCRay& r) {
  return r.tfar == -std::numeric_limits<float>::infinity();
}

/// Rays per stream call: as many as the kd-tree's stream keeps in flight many times over.
constexpr std::size_t kChunk = 256;

}  // namespace

kdt::Hit EmbreeYardstick::intersect(const kdt::Ray& ray, float tMin, float tMax) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = toEmbreeRayHit(ray, tMin, tMax);
  rtcIntersect1(impl_->scene, &context, &rh);
  return fromEmbree(rh);
}

bool EmbreeYardstick::occluded(const kdt::Ray& ray, float tMin, float tMax) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = toEmbree(ray, tMin, tMax);
  rtcOccluded1(impl_->scene, &context, &r);
  return blocked(r);
}

void EmbreeYardstick::intersect(std::span<const kdt::RayQuery> queries,
                                std::span<kdt::Hit> hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  std::vector<RTCRayHit> buffer(kChunk);
  for (std::size_t begin = 0; begin < queries.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, queries.size() - begin);
    for (std::size_t i = 0; i < n; ++i) {
      const kdt::RayQuery& q = queries[begin + i];
      buffer[i] = toEmbreeRayHit(q.ray, q.tMin, q.tMax);
    }
    rtcIntersect1M(impl_->scene, &context, buffer.data(), unsigned(n), sizeof(RTCRayHit));
    for (std::size_t i = 0; i < n; ++i) hits[begin + i] = fromEmbree(buffer[i]);
  }
}

void EmbreeYardstick::occluded(std::span<const kdt::RayQuery> queries,
                               std::span<std::uint8_t> occluded) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  std::vector<RTCRay> buffer(kChunk);
  for (std::size_t begin = 0; begin < queries.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, queries.size() - begin);
    for (std::size_t i = 0; i < n; ++i) {
      const kdt::RayQuery& q = queries[begin + i];
      buffer[i] = toEmbree(q.ray, q.tMin, q.tMax);
    }
    rtcOccluded1M(impl_->scene, &context, buffer.data(), unsigned(n), sizeof(RTCRay));
    for (std::size_t i = 0; i < n; ++i) occluded[begin + i] = blocked(buffer[i]);
  }
}

}  // namespace kdtrace::bench
#endif
